#pragma once
// Linearisation and LQR design for `rlx simulate --policy lqr` and the physics tests.
#include <Eigen/Dense>

#include "core/sim/plant.hpp"

namespace rlx {

struct LinearModel {
  Eigen::MatrixXd A;  // continuous: df/dx; discrete plants: dF/dx of the map
  Eigen::MatrixXd B;  // continuous: df/du; discrete: dF/du
  bool discrete = false;
};

// Central differences of the plant's rhs (or discrete map, with step dt) at (x0, u0).
LinearModel linearize(const Plant& plant, const Eigen::VectorXd& x0, const Eigen::VectorXd& u0,
                      double dt = 0.0, double h = 1e-6);

// Stabilising solution of A'P + PA - P B R^-1 B' P + Q = 0 by the matrix sign function of
// the Hamiltonian (Roberts 1980; Byers' determinant scaling). Throws std::runtime_error if
// it does not converge (e.g. (A, B) not stabilisable).
Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

// Stabilising solution of the discrete algebraic Riccati equation, by iterating the Riccati
// difference equation to a fixed point.
Eigen::MatrixXd solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

// Zero-order-hold discretisation of a continuous model at period dt (exact, by the matrix
// exponential of [[A, B], [0, 0]] dt).
LinearModel discretize_zoh(const LinearModel& model, double dt);

// State-feedback gain K (u = u0 - K (x - x0)) for the linear model.
Eigen::MatrixXd lqr_gain(const LinearModel& model, const Eigen::MatrixXd& Q,
                         const Eigen::MatrixXd& R);

}  // namespace rlx
