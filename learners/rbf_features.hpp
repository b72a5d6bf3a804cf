#pragma once
// A grid of Gaussian radial basis functions over the observation, the linear features of the
// classic learners td_rbf (Doya 2000) and lspi (Lagoudakis & Parr 2003); seed 000 slides 6-7
// and 20: V(s) = sum_j w_j phi_j(s) with "basis functions set by the user".
//
// Centres: n_i per dimension, evenly spaced on [low_i, high_i] (both ends included), or, for
// a periodic dimension (an angle), n_i centres on the circle [low_i, high_i) with spacing
// (high_i - low_i) / n_i and distances taken modulo the period, so the features of theta = pi
// and theta = -pi are the same. Spacing Delta_i = (high_i - low_i) / (n_i - 1) (or / n_i).
// Activation, Doya (2000) eq. (30): a_k(s) = exp(-sum_i ((s_i - c_ki) / (width Delta_i))^2),
// i.e. Gaussians of std width Delta_i / sqrt(2); normalised (Doya's "normalised Gaussian
// network"), phi_k = a_k / sum_l a_l, so the features sum to 1 and extrapolate as the
// nearest centre's value outside the grid instead of decaying to zero.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "core/config/schema.hpp"

namespace rlx {

struct RbfConfig {
  std::vector<int> counts;  // centres per dimension
  std::vector<double> low;  // grid range per dimension
  std::vector<double> high;
  std::vector<int> periodic;  // indices of periodic (angle) dimensions
  double width = 1.0;         // Gaussian width in units of the centre spacing
  bool normalize = true;
};

class RbfFeatures {
 public:
  RbfFeatures() = default;
  // Throws std::invalid_argument when the lists do not match obs_dim.
  RbfFeatures(const RbfConfig& cfg, int obs_dim);

  int size() const { return n_features_; }
  int obs_dim() const { return static_cast<int>(counts_.size()); }
  // phi(s) into `out` (size() entries, resized only when its size differs). Separable:
  // a_k = prod_i g_i(s_i, c_ki), so one exp per dimension and centre, then a product grid.
  void compute(const float* s, Eigen::VectorXd& out) const;
  // Centre k's coordinates, for docs and tests.
  Eigen::VectorXd centre(int k) const;

 private:
  std::vector<int> counts_;
  std::vector<double> low_, spacing_, period_;  // period_ 0 = not periodic
  double width_ = 1.0;
  bool normalize_ = true;
  int n_features_ = 0;
  // Scratch: the per-dimension 1-D activations, concatenated (no allocation per call).
  mutable std::vector<double> g_;
  std::vector<int> offset_;
};

// The grid as written: the options every RBF learner exposes (rbf_centres, rbf_low, rbf_high,
// rbf_periodic, rbf_width, rbf_normalize); a one-element list applies to every dimension.
struct RbfOptions {
  std::vector<int> centres{10};
  std::string low = "[-1]", high = "[1]";  // number lists (constant expressions)
  std::vector<int> periodic;
  double width = 1.0;
  bool normalize = true;
};
// A learner whose default differs sets it with default_for("rbf_normalize", ...).
Schema<RbfOptions> rbf_schema();
// The grid for an observation of obs_dim entries (lists broadcast, edges checked); throws
// ConfigError("learner.rbf_*").
RbfConfig rbf_config(const RbfOptions& options, int obs_dim);

}  // namespace rlx
