#pragma once
// The upper level's state and action space of the hierarchical learner (learners/
// hierarchical.cpp; brief robot_leg_000.md section 4): a lattice over (pitch, joint angles)
// with spacing Delta. The pitch is binned over [-pi, pi) (one bin without a pitch); each joint
// sits at its nearest lattice point goal + k Delta within [low, high], so the goal posture is
// always a lattice point. A move is a displacement in {-1, 0, +1}^J other than 0, in
// lexicographic order (8 for two joints); a move that leaves the lattice is not valid.
#include <vector>

namespace rlx {

class SubgoalLattice {
 public:
  // Throws std::invalid_argument (the caller names the key) for a goal outside [low, high] or
  // more than 2e6 cells.
  SubgoalLattice(bool with_pitch, double step, std::vector<double> low, std::vector<double> high,
                 std::vector<double> goal);

  long cells() const { return cells_; }
  int moves() const { return static_cast<int>(moves_.size()); }
  // The cell of a pitch (ignored without one) and joint angles [rad].
  long cell_of(double pitch, const double* joints) const;
  bool move_valid(long cell, int move) const;
  // The sub-goal joint angles of `move` from `cell` (a valid move).
  void subgoal_of(long cell, int move, double* goal) const;

 private:
  long points(int j) const;  // lattice points of joint j
  void cell_joints(long cell, std::vector<long>& idx) const;

  bool with_pitch_;
  double step_;
  std::vector<double> goal_;
  std::vector<int> k_min_, k_max_;
  int n_pitch_ = 1;
  long cells_ = 1;
  std::vector<std::vector<int>> moves_;
};

}  // namespace rlx
