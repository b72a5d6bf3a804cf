#include "core/control/lqr.hpp"

#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace rlx {

LinearModel linearize(const Plant& plant, const Eigen::VectorXd& x0, const Eigen::VectorXd& u0,
                      double dt, double h) {
  const int n = plant.n_states(), m = plant.n_inputs();
  LinearModel lm;
  lm.discrete = plant.info().discrete;
  lm.A.resize(n, n);
  lm.B.resize(n, m);
  Eigen::VectorXd fp(n), fm(n);
  auto f = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& out) {
    if (lm.discrete)
      plant.discrete_step(x.data(), u.data(), dt, out.data());
    else
      plant.rhs(0.0, x.data(), u.data(), out.data());
  };
  // Central differences in coordinate j of v (x or u, which f reads at x0 and u0 otherwise):
  // (f(v + h e_j) - f(v - h e_j)) / 2h.
  Eigen::VectorXd x = x0, u = u0;
  auto central = [&](Eigen::VectorXd& v, int j) -> Eigen::VectorXd {
    const double vj = v(j);
    v(j) = vj + h;
    f(x, u, fp);
    v(j) = vj - h;
    f(x, u, fm);
    v(j) = vj;
    return (fp - fm) / (2 * h);
  };
  for (int j = 0; j < n; ++j) lm.A.col(j) = central(x, j);
  for (int j = 0; j < m; ++j) lm.B.col(j) = central(u, j);
  return lm;
}

Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const int n = static_cast<int>(A.rows());
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << A, -B * R.ldlt().solve(B.transpose()), -Q, -A.transpose();
  // Newton iteration Z <- (c Z + (c Z)^-1) / 2 converges to sign(H).
  Eigen::MatrixXd Z = H;
  for (int it = 0; it < 100; ++it) {
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(Z);
    const double det = std::abs(lu.determinant());
    const double c = (det > 0 && std::isfinite(det)) ? std::pow(det, -1.0 / (2 * n)) : 1.0;
    const Eigen::MatrixXd Znext = 0.5 * (c * Z + lu.inverse() / c);
    const double change = (Znext - Z).norm() / std::max(1.0, Z.norm());
    Z = Znext;
    if (change < 1e-13) break;
  }
  // The stable invariant subspace of H is spanned by [I; P], so (Z + I)[I; P] = 0.
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + I;
  rhs << -(Z.topLeftCorner(n, n) + I), -Z.bottomLeftCorner(n, n);
  Eigen::MatrixXd P = lhs.colPivHouseholderQr().solve(rhs);
  P = 0.5 * (P + P.transpose());
  const Eigen::MatrixXd residual =
      A.transpose() * P + P * A - P * B * R.ldlt().solve(B.transpose()) * P + Q;
  if (!P.allFinite() || residual.norm() > 1e-6 * std::max(1.0, P.norm()))
    throw std::runtime_error("Riccati equation has no stabilising solution (residual " +
                             std::to_string(residual.norm()) +
                             "); is the plant controllable at this set point?");
  return P;
}

Eigen::MatrixXd solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  Eigen::MatrixXd P = Q;
  for (int it = 0; it < 100000; ++it) {
    const Eigen::MatrixXd BtP = B.transpose() * P;
    const Eigen::MatrixXd K = (R + BtP * B).ldlt().solve(BtP * A);
    const Eigen::MatrixXd Pn = A.transpose() * P * (A - B * K) + Q;
    if (!Pn.allFinite()) break;
    const double change = (Pn - P).norm() / std::max(1.0, Pn.norm());
    P = 0.5 * (Pn + Pn.transpose());
    if (change < 1e-12) return P;
  }
  throw std::runtime_error("discrete Riccati iteration did not converge");
}

LinearModel discretize_zoh(const LinearModel& model, double dt) {
  if (model.discrete) return model;
  const auto n = model.A.rows(), m = model.B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = model.A * dt;
  M.topRightCorner(n, m) = model.B * dt;
  const Eigen::MatrixXd E = M.exp();
  return {E.topLeftCorner(n, n), E.topRightCorner(n, m), true};
}

Eigen::MatrixXd lqr_gain(const LinearModel& model, const Eigen::MatrixXd& Q,
                         const Eigen::MatrixXd& R) {
  if (model.discrete) {
    const Eigen::MatrixXd P = solve_dare(model.A, model.B, Q, R);
    const Eigen::MatrixXd BtP = model.B.transpose() * P;
    return (R + BtP * model.B).ldlt().solve(BtP * model.A);
  }
  const Eigen::MatrixXd P = solve_care(model.A, model.B, Q, R);
  return R.ldlt().solve(model.B.transpose() * P);
}

}  // namespace rlx
