#include <catch2/catch.hpp>
#include <cmath>

#include "core/control/lqr.hpp"

using namespace rlx;

TEST_CASE("CARE of the double integrator matches the closed form", "[unit][lqr]") {
  Eigen::MatrixXd A(2, 2), B(2, 1), Q = Eigen::MatrixXd::Identity(2, 2), R(1, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  R << 1;
  // P = [[sqrt(3), 1], [1, sqrt(3)]], K = [1, sqrt(3)] (worked out by hand from the CARE).
  const Eigen::MatrixXd P = solve_care(A, B, Q, R);
  CHECK(P(0, 0) == Approx(std::sqrt(3.0)));
  CHECK(P(0, 1) == Approx(1.0));
  CHECK(P(1, 1) == Approx(std::sqrt(3.0)));
  LinearModel lm{A, B, false};
  const Eigen::MatrixXd K = lqr_gain(lm, Q, R);
  CHECK(K(0, 0) == Approx(1.0));
  CHECK(K(0, 1) == Approx(std::sqrt(3.0)));
}

TEST_CASE("CARE of an unstable 4-state system: residual and closed-loop stability", "[unit][lqr]") {
  // Linearised cart-pole of 001 eq. (3.1) at upright: theta'' = (g m a theta + m a u) / (a^2 m +
  // J).
  const double m = 0.3553, a = 0.42, J = 0.03614, g = 9.81, d = 0.005, den = a * a * m + J;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4), B = Eigen::MatrixXd::Zero(4, 1);
  A(0, 1) = 1;
  A(2, 3) = 1;
  A(3, 2) = g * m * a / den;
  A(3, 3) = -d / den;
  B(1, 0) = 1;
  B(3, 0) = m * a / den;
  const Eigen::MatrixXd Q = Eigen::Vector4d(10, 1, 10, 1).asDiagonal();
  Eigen::MatrixXd R(1, 1);
  R << 0.1;
  const Eigen::MatrixXd P = solve_care(A, B, Q, R);
  const Eigen::MatrixXd res =
      A.transpose() * P + P * A - P * B * R.inverse() * B.transpose() * P + Q;
  CHECK(res.norm() < 1e-8 * P.norm());
  const Eigen::MatrixXd K = R.inverse() * B.transpose() * P;
  const Eigen::VectorXcd eig = (A - B * K).eigenvalues();
  for (int i = 0; i < eig.size(); ++i) CHECK(eig(i).real() < 0);
}

TEST_CASE("DARE gives a stabilising discrete gain", "[unit][lqr]") {
  const double dt = 0.05;
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1 + 15 * dt * dt, dt, 15 * dt, 1;  // pendulum-like, unstable
  B << 3 * dt * dt, 3 * dt;
  LinearModel lm{A, B, true};
  const Eigen::MatrixXd K =
      lqr_gain(lm, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1));
  const Eigen::VectorXcd eig = (A - B * K).eigenvalues();
  for (int i = 0; i < eig.size(); ++i) CHECK(std::abs(eig(i)) < 1.0);
}
