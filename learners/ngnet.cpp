#include "learners/ngnet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rlx {

AllocatingNgnet::AllocatingNgnet(std::vector<double> widths, double a_min, int max_units)
    : a_min_(a_min), max_units_(max_units) {
  if (widths.empty()) throw std::invalid_argument("NGnet: no input dimension");
  for (double w : widths) {
    if (!(w > 0.0)) throw std::invalid_argument("NGnet: every width must be > 0");
    inv_width_.push_back(1.0 / w);
  }
}

double AllocatingNgnet::features(const double* x, std::vector<double>& b) const {
  const int k_units = size(), d = dim();
  b.resize(static_cast<std::size_t>(k_units));
  if (k_units == 0) return 0.0;
  raw_.resize(static_cast<std::size_t>(k_units));
  // Normalise in log space: b_k = exp(-(q_k - q_min)) / sum_l exp(-(q_l - q_min)), so a point
  // far from every unit still gets finite features (all a_k would underflow to 0).
  double q_min = std::numeric_limits<double>::infinity();
  for (int k = 0; k < k_units; ++k) {
    const double* c = &centres_[static_cast<std::size_t>(k) * static_cast<std::size_t>(d)];
    double q = 0.0;
    for (int i = 0; i < d; ++i) {
      const double z = (x[i] - c[i]) * inv_width_[static_cast<std::size_t>(i)];
      q += z * z;
    }
    raw_[static_cast<std::size_t>(k)] = q;
    q_min = std::min(q_min, q);
  }
  double sum = 0.0;
  for (int k = 0; k < k_units; ++k) {
    const double e = std::exp(-(raw_[static_cast<std::size_t>(k)] - q_min));
    b[static_cast<std::size_t>(k)] = e;
    sum += e;
  }
  for (double& v : b) v /= sum;
  return std::exp(-q_min);
}

void AllocatingNgnet::add_unit(const double* x) {
  if (full()) throw std::logic_error("NGnet: add_unit beyond max_units");
  centres_.insert(centres_.end(), x, x + dim());
}

void AllocatingNgnet::visit_state(StateVisitor& v, const std::string& prefix) {
  v.vector(prefix + ".centres", centres_);
  if (v.loading() && (centres_.size() % inv_width_.size() != 0 || size() > max_units_))
    throw std::runtime_error("tensor '" + prefix + ".centres' does not hold whole units of " +
                             std::to_string(dim()) + " inputs within max_units");
}

}  // namespace rlx
