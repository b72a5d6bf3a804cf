#pragma once
// A normalised Gaussian network whose units are allocated on demand (Doya 2000, section 5,
// eq. 21; Morimoto & Doya 2001 used it for the stand-up's lower-level modules, brief
// robot_leg_000.md section 5):
//   a_k(x) = exp(-|| S (x - c_k) ||^2),  b_k(x) = a_k(x) / sum_l a_l(x),
// S = diag(1 / width_i). A new unit is placed at x when no unit is active above a_min there
// (max_k a_k(x) < a_min), up to max_units. The centres are learning state (checkpointed);
// the weights over the units live with whoever uses the features.
#include <string>
#include <vector>

#include "core/learn/state_visitor.hpp"

namespace rlx {

class AllocatingNgnet {
 public:
  AllocatingNgnet(std::vector<double> widths, double a_min, int max_units);

  int dim() const { return static_cast<int>(inv_width_.size()); }
  int size() const { return static_cast<int>(centres_.size() / inv_width_.size()); }
  bool full() const { return size() >= max_units_; }

  // The normalised activations b(x) of every unit into b (resized to size()); returns the
  // largest raw activation max_k a_k(x) (0 with no unit: b is then empty).
  double features(const double* x, std::vector<double>& b) const;
  // Adds a unit centred at x; the caller checked the allocation rule (features() < a_min).
  void add_unit(const double* x);
  double a_min() const { return a_min_; }

  // The centres, saved as `<prefix>.centres` (size() x dim()).
  void visit_state(StateVisitor& v, const std::string& prefix);

 private:
  std::vector<double> inv_width_;
  double a_min_;
  int max_units_;
  std::vector<double> centres_;  // row-major: dim() entries per unit
  mutable std::vector<double> raw_;
};

}  // namespace rlx
