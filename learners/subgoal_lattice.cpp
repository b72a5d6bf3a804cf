#include "learners/subgoal_lattice.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rlx {
namespace {

constexpr double kPi = std::numbers::pi;

double wrap_pi(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

}  // namespace

SubgoalLattice::SubgoalLattice(bool with_pitch, double step, std::vector<double> low,
                               std::vector<double> high, std::vector<double> goal)
    : with_pitch_(with_pitch), step_(step), goal_(std::move(goal)) {
  const std::size_t nj = goal_.size();
  for (std::size_t i = 0; i < nj; ++i) {
    if (!(goal_[i] >= low[i] && goal_[i] <= high[i]))
      throw std::invalid_argument(fmt::format("entry {} lies outside [joint_low, joint_high]", i));
    k_min_.push_back(static_cast<int>(std::ceil((low[i] - goal_[i]) / step_ - 1e-9)));
    k_max_.push_back(static_cast<int>(std::floor((high[i] - goal_[i]) / step_ + 1e-9)));
  }
  n_pitch_ = with_pitch_ ? static_cast<int>(std::ceil(2.0 * kPi / step_ - 1e-9)) : 1;
  cells_ = n_pitch_;
  for (std::size_t i = 0; i < nj; ++i) cells_ *= k_max_[i] - k_min_[i] + 1;
  if (cells_ > 2'000'000) throw std::invalid_argument("gives more than 2e6 upper-level cells");
  int combos = 1;
  for (std::size_t j = 0; j < nj; ++j) combos *= 3;
  for (int c = 0; c < combos; ++c) {
    std::vector<int> d;
    for (std::size_t j = 0, r = static_cast<std::size_t>(c); j < nj; ++j, r /= 3)
      d.push_back(static_cast<int>(r % 3) - 1);
    if (std::any_of(d.begin(), d.end(), [](int x) { return x != 0; })) moves_.push_back(d);
  }
}

long SubgoalLattice::points(int j) const {
  const auto k = static_cast<std::size_t>(j);
  return k_max_[k] - k_min_[k] + 1;
}

long SubgoalLattice::cell_of(double pitch, const double* joints) const {
  long cell = 0;
  if (with_pitch_)
    cell = std::clamp(static_cast<long>(std::floor((wrap_pi(pitch) + kPi) / step_)), 0L,
                      static_cast<long>(n_pitch_ - 1));
  for (std::size_t k = 0; k < goal_.size(); ++k) {
    // The nearest lattice point goal + i Delta, as 0 .. points - 1.
    const long i = std::lround((joints[k] - goal_[k]) / step_);
    cell = cell * points(static_cast<int>(k)) +
           (std::clamp(i, static_cast<long>(k_min_[k]), static_cast<long>(k_max_[k])) - k_min_[k]);
  }
  return cell;
}

// The joint lattice indices of a cell (innermost joint last).
void SubgoalLattice::cell_joints(long cell, std::vector<long>& idx) const {
  const int nj = static_cast<int>(goal_.size());
  idx.assign(goal_.size(), 0);
  for (int j = nj - 1; j >= 0; --j) {
    idx[static_cast<std::size_t>(j)] = cell % points(j);
    cell /= points(j);
  }
}

bool SubgoalLattice::move_valid(long cell, int move) const {
  std::vector<long> idx;
  cell_joints(cell, idx);
  for (std::size_t j = 0; j < goal_.size(); ++j) {
    const long k = idx[j] + moves_[static_cast<std::size_t>(move)][j];
    if (k < 0 || k >= points(static_cast<int>(j))) return false;
  }
  return true;
}

void SubgoalLattice::subgoal_of(long cell, int move, double* goal) const {
  std::vector<long> idx;
  cell_joints(cell, idx);
  for (std::size_t k = 0; k < goal_.size(); ++k) {
    const long i = idx[k] + k_min_[k] + moves_[static_cast<std::size_t>(move)][k];
    goal[k] = goal_[k] + static_cast<double>(i) * step_;
  }
}

}  // namespace rlx
