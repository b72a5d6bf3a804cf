#include "learners/rbf_features.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/config_error.hpp"
#include "learners/number_list.hpp"

namespace rlx {

RbfFeatures::RbfFeatures(const RbfConfig& cfg, int obs_dim)
    : counts_(cfg.counts), width_(cfg.width), normalize_(cfg.normalize) {
  const auto n = static_cast<std::size_t>(obs_dim);
  if (counts_.size() != n || cfg.low.size() != n || cfg.high.size() != n)
    throw std::invalid_argument(fmt::format(
        "RBF grid: rbf_centres, rbf_low and rbf_high need {} entries (one per observation), "
        "got {}, {} and {}",
        obs_dim, counts_.size(), cfg.low.size(), cfg.high.size()));
  if (!(width_ > 0.0)) throw std::invalid_argument("RBF grid: rbf_width must be > 0");
  period_.assign(n, 0.0);
  for (int p : cfg.periodic) {
    if (p < 0 || p >= obs_dim)
      throw std::invalid_argument(fmt::format(
          "RBF grid: rbf_periodic index {} is not an observation (0..{})", p, obs_dim - 1));
    period_[static_cast<std::size_t>(p)] =
        cfg.high[static_cast<std::size_t>(p)] - cfg.low[static_cast<std::size_t>(p)];
  }
  low_ = cfg.low;
  spacing_.resize(n);
  offset_.resize(n + 1, 0);
  n_features_ = 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (counts_[i] < 1) throw std::invalid_argument("RBF grid: rbf_centres entries must be >= 1");
    const double range = cfg.high[i] - cfg.low[i];
    if (!(range > 0.0))
      throw std::invalid_argument(
          fmt::format("RBF grid: rbf_high[{}] must exceed rbf_low[{}]", i, i));
    // A periodic dimension has n centres on the circle (no duplicate at `high`); an open one
    // has both ends as centres. A single centre sits at the middle with the range as width.
    if (period_[i] > 0.0)
      spacing_[i] = range / counts_[i];
    else if (counts_[i] > 1)
      spacing_[i] = range / (counts_[i] - 1);
    else {
      spacing_[i] = range;
      low_[i] = cfg.low[i] + 0.5 * range;
    }
    offset_[i + 1] = offset_[i] + counts_[i];
    n_features_ *= counts_[i];
  }
  g_.resize(static_cast<std::size_t>(offset_[n]));
}

void RbfFeatures::compute(const float* s, Eigen::VectorXd& out) const {
  if (out.size() != n_features_) out.resize(n_features_);
  const std::size_t n = counts_.size();
  // Per dimension: g_i(c) = exp(-((s_i - c) / (width Delta_i))^2). The product of the
  // per-dimension sums is the sum over the grid, so normalising each dimension normalises
  // phi exactly; subtracting the smallest squared distance first keeps far-off states
  // (e.g. |omega| beyond the grid) from underflowing to 0/0.
  for (std::size_t i = 0; i < n; ++i) {
    const double scale = 1.0 / (width_ * spacing_[i]);
    double* g = g_.data() + offset_[i];
    double dmin = std::numeric_limits<double>::infinity();
    for (int c = 0; c < counts_[i]; ++c) {
      double d = static_cast<double>(s[i]) - (low_[i] + c * spacing_[i]);
      if (period_[i] > 0.0) d -= period_[i] * std::nearbyint(d / period_[i]);
      d *= scale;
      g[c] = d * d;
      dmin = std::min(dmin, g[c]);
    }
    double sum = 0.0;
    for (int c = 0; c < counts_[i]; ++c) {
      g[c] = std::exp(-(normalize_ ? g[c] - dmin : g[c]));
      sum += g[c];
    }
    if (normalize_)
      for (int c = 0; c < counts_[i]; ++c) g[c] /= sum;
  }
  // Tensor product, last dimension fastest (feature k = sum_i idx_i * stride_i).
  out(0) = 1.0;
  int filled = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double* g = g_.data() + offset_[i];
    // Expand in place from the back so every old entry is read before it is overwritten.
    for (int k = filled - 1; k >= 0; --k) {
      const double base = out(k);
      for (int c = counts_[i] - 1; c >= 0; --c) out(k * counts_[i] + c) = base * g[c];
    }
    filled *= counts_[i];
  }
}

Eigen::VectorXd RbfFeatures::centre(int k) const {
  const std::size_t n = counts_.size();
  Eigen::VectorXd c(static_cast<Eigen::Index>(n));
  for (std::size_t i = n; i-- > 0;) {
    const int idx = k % counts_[i];
    k /= counts_[i];
    c(static_cast<Eigen::Index>(i)) = low_[i] + idx * spacing_[i];
  }
  return c;
}

Schema<RbfOptions> rbf_schema() {
  using O = RbfOptions;
  Schema<O> s("rbf grid");
  s.int_list("rbf_centres", &O::centres,
             "RBF centres per observation dimension; one entry = the same for every dimension", 1,
             1e4);
  s.text("rbf_low", &O::low,
         "lower end of the centre grid per dimension (constant expressions, e.g. [-pi, -8])");
  s.text("rbf_high", &O::high, "upper end of the centre grid per dimension");
  s.int_list("rbf_periodic", &O::periodic,
             "0-based indices of periodic (angle) dimensions: centres on [low, high) as a circle",
             0, 1e4);
  s.number("rbf_width", &O::width, "",
           "Gaussian width in centre spacings: a = exp(-sum ((s - c) / (width * spacing))^2)", 1e-6,
           1e6);
  s.boolean("rbf_normalize", &O::normalize,
            "normalised Gaussian network: phi = a / sum(a) (Doya 2000)");
  return s;
}

RbfConfig rbf_config(const RbfOptions& o, int obs_dim) {
  RbfConfig c;
  const auto n = static_cast<std::size_t>(obs_dim);
  auto broadcast = [&](auto list, const char* name) {
    if (list.size() == 1 && n > 1) list.assign(n, list[0]);
    if (list.size() != n)
      throw ConfigError(std::string("learner.") + name,
                        fmt::format("has {} entries; expected 1 or {} (one per observation)",
                                    list.size(), obs_dim));
    return list;
  };
  c.counts = broadcast(o.centres, "rbf_centres");
  c.low = broadcast(parse_number_list(o.low, "learner.rbf_low"), "rbf_low");
  c.high = broadcast(parse_number_list(o.high, "learner.rbf_high"), "rbf_high");
  c.periodic = o.periodic;
  for (int p : c.periodic)
    if (p >= obs_dim)
      throw ConfigError("learner.rbf_periodic",
                        fmt::format("index {} is not an observation (0..{})", p, obs_dim - 1));
  for (std::size_t i = 0; i < n; ++i)
    if (!(c.high[i] > c.low[i]))
      throw ConfigError(
          "learner.rbf_high",
          fmt::format("rbf_high[{}] = {} must exceed rbf_low[{}] = {}", i, c.high[i], i, c.low[i]));
  c.width = o.width;
  c.normalize = o.normalize;
  return c;
}

}  // namespace rlx
