// Plants against closed forms, linearisations, hand-worked numbers and their own equations.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "plants/cartpole.hpp"
#include "plants/continuum3.hpp"
#include "plants/meur/meur_lateral.hpp"
#include "plants/meur/meur_longitudinal.hpp"
#include "plants/pendulum.hpp"
#include "plants/pendulum_gym.hpp"
#include "plants/registry.hpp"

namespace {

using rlx::Plant;
using State = std::vector<double>;

constexpr double kPi = 3.14159265358979323846;

State rhs_of(const Plant& p, const State& x, const State& u) {
  State dx(x.size());
  p.rhs(0.0, x.data(), u.data(), dx.data());
  return dx;
}

// Central-difference Jacobians of the rhs: A = df/dx, B = df/du (row-major).
struct Linearisation {
  std::vector<std::vector<double>> A, B;
};
Linearisation linearise(const Plant& p, const State& x0, const State& u0, double h) {
  const std::size_t n = x0.size(), m = u0.size();
  Linearisation lin{std::vector<std::vector<double>>(n, std::vector<double>(n)),
                    std::vector<std::vector<double>>(n, std::vector<double>(m))};
  // Central differences in coordinate j of v (x or u; the other stays at x0 or u0) into
  // column j of `out`.
  State x = x0, u = u0;
  auto central = [&](State& v, std::size_t j, std::vector<std::vector<double>>& out) {
    const double vj = v[j];
    v[j] = vj + h;
    const State fp = rhs_of(p, x, u);
    v[j] = vj - h;
    const State fm = rhs_of(p, x, u);
    v[j] = vj;
    for (std::size_t i = 0; i < n; ++i) out[i][j] = (fp[i] - fm[i]) / (2 * h);
  };
  for (std::size_t j = 0; j < n; ++j) central(x, j, lin.A);
  for (std::size_t j = 0; j < m; ++j) central(u, j, lin.B);
  return lin;
}

// A local classic RK4 step so these tests do not depend on core/sim's integrators.
void rk4_step(const Plant& p, State& x, const State& u, double h) {
  const std::size_t n = x.size();
  State k1 = rhs_of(p, x, u), tmp(n);
  for (std::size_t i = 0; i < n; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
  State k2 = rhs_of(p, tmp, u);
  for (std::size_t i = 0; i < n; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
  State k3 = rhs_of(p, tmp, u);
  for (std::size_t i = 0; i < n; ++i) tmp[i] = x[i] + h * k3[i];
  State k4 = rhs_of(p, tmp, u);
  for (std::size_t i = 0; i < n; ++i) x[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

// Built through the registry from written overrides (name -> text), as a scenario does.
std::unique_ptr<Plant> make(const std::string& name, const rlx::OptionValues& values = {}) {
  return rlx::find_plant(name).make(values);
}

// Tip by the textbook arc sums (cos/sin differences), independent of the chord form used in
// plants/continuum3.cpp: section i adds ((cos A_i - cos A_{i-1}) / k_i, (sin A_i - sin A_{i-1})
// / k_i) with A_i the heading after section i.
std::array<double, 2> arc_sum_tip(const std::array<double, 3>& k, double L) {
  double A = 0.0, x = 0.0, y = 0.0;
  for (double ki : k) {
    const double A1 = A + ki * L;
    x += (std::cos(A1) - std::cos(A)) / ki;
    y += (std::sin(A1) - std::sin(A)) / ki;
    A = A1;
  }
  return {x, y};
}

}  // namespace

// ---------------------------------------------------------------- continuum3 (seed 003)

TEST_CASE("continuum3: equal curvatures form one arc of length 0.3 m", "[physics][plants]") {
  for (double k : {4.0, 7.5, 10.0, 16.0}) {
    // One arc from (0,0) heading +y, bending towards -x: x = (cos(kL) - 1)/k, y = sin(kL)/k.
    const Eigen::Vector2d tip = rlx::continuum::forward_kinematics({k, k, k}, 0.1);
    CHECK(tip.x() == Approx((std::cos(0.3 * k) - 1.0) / k).margin(1e-15));
    CHECK(tip.y() == Approx(std::sin(0.3 * k) / k).margin(1e-15));
    CHECK(tip.x() < 0.0);  // counter-clockwise: towards -x
  }
  // Nearly straight: the series branch gives the straight-line tip (0, 0.3).
  const Eigen::Vector2d straight = rlx::continuum::forward_kinematics({0.0, 0.0, 0.0}, 0.1);
  CHECK(straight.x() == Approx(0.0).margin(1e-15));
  CHECK(straight.y() == Approx(0.3).epsilon(1e-15));
}

TEST_CASE("continuum3: mixed curvatures match the arc-sum formula", "[physics][plants]") {
  const std::array<std::array<double, 3>, 4> configs = {
      {{4.0, 16.0, 4.0}, {16.0, 4.0, 10.0}, {12.0, 5.0, 8.0}, {4.0, 4.0, 16.0}}};
  for (const auto& k : configs) {
    const auto ref = arc_sum_tip(k, 0.1);
    const Eigen::Vector2d tip = rlx::continuum::forward_kinematics({k[0], k[1], k[2]}, 0.1);
    CHECK(tip.x() == Approx(ref[0]).margin(1e-14));
    CHECK(tip.y() == Approx(ref[1]).margin(1e-14));
  }
}

TEST_CASE("continuum3: the seed's curvatures reach the goal (-0.2, 0.15)", "[physics][plants]") {
  // docs/sources.md: kappa = (4.8, 9.0, 4.6). By hand (arc sums): headings 0.48, 1.38, 1.84 rad,
  // x = -0.023544 - 0.077483 - 0.099044 = -0.200071, y = 0.096204 + 0.057786 - 0.003885 =
  // 0.150105. the planning notes said "within 0.1 mm"; the exact figure is 0.127 mm (dx = -0.071
  // mm, dy = +0.105 mm), i.e. the curvatures are the goal rounded to two digits.
  const Eigen::Vector2d tip = rlx::continuum::forward_kinematics({4.8, 9.0, 4.6}, 0.1);
  CHECK(tip.x() == Approx(-0.200071).margin(1e-6));
  CHECK(tip.y() == Approx(0.150105).margin(1e-6));
  const double d = std::hypot(tip.x() + 0.2, tip.y() - 0.15);
  CHECK(d < 0.13e-3);
  CHECK(d < 0.025);  // well inside the paper's goal radius
}

TEST_CASE("continuum3: task space of the default bounds", "[physics][plants]") {
  // docs/sources.md: x in [-0.25, -0.057], y in [-0.10, 0.233] over kappa in [4, 16]^3.
  double xmin = 1, xmax = -1, ymin = 1, ymax = -1;
  const int n = 25;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) {
        const double ka = 4 + 12.0 * a / (n - 1), kb = 4 + 12.0 * b / (n - 1),
                     kc = 4 + 12.0 * c / (n - 1);
        const Eigen::Vector2d t = rlx::continuum::forward_kinematics({ka, kb, kc}, 0.1);
        xmin = std::min(xmin, t.x());
        xmax = std::max(xmax, t.x());
        ymin = std::min(ymin, t.y());
        ymax = std::max(ymax, t.y());
      }
  CHECK(xmin == Approx(-0.25).margin(1e-3));
  CHECK(xmax == Approx(-0.057).margin(1e-3));
  CHECK(ymin == Approx(-0.10).margin(1e-3));
  CHECK(ymax == Approx(0.233).margin(1e-3));
}

TEST_CASE("continuum3: numerical and analytic Jacobians agree", "[physics][plants]") {
  const std::array<Eigen::Vector3d, 6> configs = {
      Eigen::Vector3d{4.8, 9.0, 4.6},    Eigen::Vector3d{4.0, 4.0, 4.0},
      Eigen::Vector3d{16.0, 16.0, 16.0}, Eigen::Vector3d{4.0, 16.0, 7.3},
      Eigen::Vector3d{13.1, 5.2, 11.9},  Eigen::Vector3d{1e-6, 0.0, 2e-5}};  // series branch
  for (const Eigen::Vector3d& k : configs) {
    const auto ja = rlx::continuum::analytic_jacobian(k, 0.1);
    const auto jn = rlx::continuum::numerical_jacobian(k, 0.1, 1e-6);
    const double err = (ja - jn).cwiseAbs().maxCoeff();
    INFO("kappa = " << k.transpose() << ", max |J_a - J_n| = " << err);
    CHECK(err < 1e-6 * ja.cwiseAbs().maxCoeff());
    CHECK(ja.cwiseAbs().maxCoeff() > 1e-3);  // not trivially zero
  }
  // Last section of a straight robot: dtip/dkappa3 = (-L^2/2, 0) (small-angle arc).
  const auto j0 = rlx::continuum::analytic_jacobian({0.0, 0.0, 0.0}, 0.1);
  CHECK(j0(0, 2) == Approx(-0.005).epsilon(1e-12));
  CHECK(j0(1, 2) == Approx(0.0).margin(1e-15));
  // First section: the rest of the robot (0.2 m) swings rigidly too: -(L^2/2 + L * 0.2).
  CHECK(j0(0, 0) == Approx(-0.025).epsilon(1e-12));
}

TEST_CASE("continuum3: rhs, bounds and complete_state", "[physics][plants]") {
  auto p = make("continuum3");
  State x = {4.8, 9.0, 4.6, 0.0, 0.0};
  p->complete_state(x.data());
  const Eigen::Vector2d tip = rlx::continuum::forward_kinematics({4.8, 9.0, 4.6});
  CHECK(x[3] == tip.x());
  CHECK(x[4] == tip.y());

  const State u = {0.5, -1.0, 0.25};
  const State dx = rhs_of(*p, x, u);
  CHECK(dx[0] == 0.5);
  CHECK(dx[1] == -1.0);
  CHECK(dx[2] == 0.25);
  const Eigen::Vector2d v =
      rlx::continuum::analytic_jacobian({4.8, 9.0, 4.6}) * Eigen::Vector3d(0.5, -1.0, 0.25);
  CHECK(dx[3] == Approx(v.x()).margin(1e-10));
  CHECK(dx[4] == Approx(v.y()).margin(1e-10));

  // At a bound a rate that pushes outward is stopped, one that pushes inward is not; rates
  // beyond the input bound are clipped.
  const State at_bounds = {4.0, 16.0, 10.0, 0.0, 0.0};
  const State out = rhs_of(*p, at_bounds, {-1.0, 1.0, 3.0});
  CHECK(out[0] == 0.0);
  CHECK(out[1] == 0.0);
  CHECK(out[2] == 1.0);
  const State in = rhs_of(*p, at_bounds, {1.0, -1.0, 0.0});
  CHECK(in[0] == 1.0);
  CHECK(in[1] == -1.0);

  // With the curvatures fixed the tip does not move.
  const State still = rhs_of(*p, x, {0.0, 0.0, 0.0});
  CHECK(still[3] == 0.0);
  CHECK(still[4] == 0.0);
}

TEST_CASE("continuum3: an Euler rollout (paper eq. 4) tracks the forward kinematics",
          "[physics][plants]") {
  auto p = make("continuum3");
  State x = {6.0, 8.0, 10.0, 0.0, 0.0};
  p->complete_state(x.data());
  const State u = {0.3, -0.2, 0.1};
  const double dt = 0.05;
  for (int k = 0; k < 100; ++k) {  // 5 s
    const State dx = rhs_of(*p, x, u);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += dt * dx[i];
  }
  CHECK(x[0] == Approx(7.5).epsilon(1e-12));
  CHECK(x[1] == Approx(7.0).epsilon(1e-12));
  CHECK(x[2] == Approx(10.5).epsilon(1e-12));
  // The integrated tip drifts from fk(kappa) by O(dt): here well under a millimetre.
  const Eigen::Vector2d fk = rlx::continuum::forward_kinematics({x[0], x[1], x[2]});
  const double drift = std::hypot(x[3] - fk.x(), x[4] - fk.y());
  INFO("Euler tip drift after 5 s: " << drift << " m");
  CHECK(drift < 1e-3);
  CHECK(drift > 0.0);  // it is the paper's integrated model, not fk itself
}

// ---------------------------------------------------------------- MEUR (seed 002)

namespace {

// The nonlinear rhs must satisfy the printed equations (2.9) / (2.20) exactly.
void check_lateral_residual(const Plant& p, const State& x, double tau) {
  const double m1 = 5.5, m2 = 1.5, J1 = 0.086, J2 = 0.017, L1 = 0.18, L2 = 0.316, g = 9.81;
  const State dx = rhs_of(p, x, {tau});
  const double th_dd = dx[1], ph_dd = dx[3];
  const double r1 = (m1 * L1 * L1 + J1 + m2 * L2 * L2 + J2) * th_dd + J2 * ph_dd -
                    (m1 * L1 + m2 * L2) * g * std::sin(x[0]);
  const double r2 = J2 * th_dd + J2 * ph_dd - tau;
  CHECK(r1 == Approx(0.0).margin(1e-12));
  CHECK(r2 == Approx(0.0).margin(1e-12));
}

void check_longitudinal_residual(const Plant& p, const State& x, double tau) {
  const double m3 = 0.115, m4 = 7.0, J3 = 0.0001, J4 = 0.122, L4 = 0.21, r = 0.05, g = 9.81;
  const double Jeq = m3 * r * r + m4 * r * r + J3;  // (2.21)
  const State dx = rhs_of(p, x, {tau});
  const double th = x[0], dth = x[1], th_dd = dx[1], ph_dd = dx[3];
  const double c = std::cos(th), s = std::sin(th);
  const double r1 =
      Jeq * ph_dd + (Jeq + m4 * r * L4 * c) * th_dd - m4 * r * L4 * dth * dth * s - tau;
  const double r2 = (Jeq + m4 * r * L4 * c) * ph_dd +
                    (Jeq + m4 * L4 * L4 + J4 + 2 * m4 * r * L4 * c) * th_dd -
                    m4 * r * L4 * dth * dth * s - m4 * g * L4 * s;
  CHECK(r1 == Approx(0.0).margin(1e-12));
  CHECK(r2 == Approx(0.0).margin(1e-12));
}

}  // namespace

TEST_CASE("meur: nonlinear rhs solves (2.9) and (2.20)", "[physics][plants]") {
  auto lat = make("meur_lateral");
  auto lon = make("meur_longitudinal");
  for (const State& x :
       {State{0.3, -1.2, 0.0, 40.0}, State{-1.0, 2.0, 5.0, -3.0}, State{2.5, 0.5, 1.0, 0.0}}) {
    for (double tau : {0.0, 0.7, -1.1}) {
      check_lateral_residual(*lat, x, tau);
      check_longitudinal_residual(*lon, x, tau);
      const State dl = rhs_of(*lat, x, {tau});
      const State dg = rhs_of(*lon, x, {tau});
      CHECK(dl[0] == x[1]);
      CHECK(dl[2] == x[3]);
      CHECK(dg[0] == x[1]);
      CHECK(dg[2] == x[3]);
    }
  }
}

TEST_CASE("meur: linear models (2.14), (2.24) are the linearisations at upright",
          "[physics][plants]") {
  for (const std::string name : {"meur_lateral", "meur_longitudinal"}) {
    auto nl = make(name, {{"linear", "false"}});
    auto li = make(name, {{"linear", "true"}});
    const State x0(4, 0.0), u0 = {0.0};
    const Linearisation a = linearise(*nl, x0, u0, 1e-5);
    const Linearisation b = linearise(*li, x0, u0, 1e-3);  // exact for a linear rhs
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        INFO(name << " A[" << i << "][" << j << "]");
        CHECK(a.A[i][j] == Approx(b.A[i][j]).epsilon(1e-8).margin(1e-8));
      }
      INFO(name << " B[" << i << "]");
      CHECK(a.B[i][0] == Approx(b.B[i][0]).epsilon(1e-8).margin(1e-8));
    }
    CHECK(b.A[1][0] > 0.0);  // upright is unstable
    CHECK(b.B[1][0] < 0.0);  // motor torque reacts on the body with the opposite sign
  }
  // (2.24) by hand with Table 2.1 and m4 = 7: J_eq = 0.0178875, J_eq,lon2 = 0.5955875 -
  // 0.0913875^2 / 0.0178875 = 0.128687, A[1][0] = m4 g L4 / J_eq,lon2 = 112.06 1/s^2.
  auto li = make("meur_longitudinal", {{"linear", "1"}});
  CHECK(rhs_of(*li, {1.0, 0.0, 0.0, 0.0}, {0.0})[1] == Approx(112.06).epsilon(1e-4));
  // (2.14) by hand: c / M = (5.5 0.18 + 1.5 0.316) 9.81 / (5.5 0.18^2 + 0.086 + 1.5 0.316^2)
  // = 1.464 9.81 / 0.413984 = 14.36184 / 0.413984 = 34.692 1/s^2.
  auto ll = make("meur_lateral", {{"linear", "1"}});
  CHECK(rhs_of(*ll, {1.0, 0.0, 0.0, 0.0}, {0.0})[1] == Approx(34.692).epsilon(1e-4));
}

TEST_CASE("meur: nonlinear and linear rhs differ by O(theta^2) near upright", "[physics][plants]") {
  for (const std::string name : {"meur_lateral", "meur_longitudinal"}) {
    auto nl = make(name, {{"linear", "false"}});
    auto li = make(name, {{"linear", "true"}});
    for (int i : {1, 3}) {
      double rel[2];
      const double thetas[2] = {1e-3, 1e-2};
      for (int k = 0; k < 2; ++k) {
        const State x = {thetas[k], thetas[k], 0.0, 0.0};
        const State fa = rhs_of(*nl, x, {0.0}), fb = rhs_of(*li, x, {0.0});
        rel[k] = std::abs(fa[i] - fb[i]) / std::abs(fb[i]);
        INFO(name << " theta=" << thetas[k] << " component " << i << " rel diff " << rel[k]);
        CHECK(rel[k] < 10 * thetas[k] * thetas[k]);
      }
      // Quadratic: ten times the angle gives a hundred times the difference.
      INFO(name << " component " << i << " ratio " << rel[1] / rel[0]);
      CHECK(rel[1] / rel[0] == Approx(100.0).epsilon(0.05));
    }
  }
}

TEST_CASE("meur: stabilised trajectories of both models agree over 1 s", "[physics][plants]") {
  for (const std::string name : {"meur_lateral", "meur_longitudinal"}) {
    auto nl = make(name, {{"linear", "false"}});
    auto li = make(name, {{"linear", "true"}});
    // Upright is unstable, so close a PD loop on the body angle placing the linear model's
    // poles at a double root -10 1/s: theta'' = a theta + b tau, tau = -(kp theta + kd dtheta).
    const Linearisation lin = linearise(*li, State(4, 0.0), {0.0}, 1e-3);
    const double a = lin.A[1][0], b = lin.B[1][0];
    const double kp = (a + 100.0) / b, kd = 20.0 / b;
    State xa = {0.01, 0.0, 0.0, 0.0}, xb = xa;
    double max_diff = 0.0, max_theta = 0.0;
    const double h = 0.01;
    for (int k = 0; k < 100; ++k) {
      const State ua = {-(kp * xa[0] + kd * xa[1])}, ub = {-(kp * xb[0] + kd * xb[1])};
      rk4_step(*nl, xa, ua, h);
      rk4_step(*li, xb, ub, h);
      max_diff = std::max(max_diff, std::abs(xa[0] - xb[0]));
      max_theta = std::max(max_theta, std::abs(xb[0]));
    }
    INFO(name << ": max |theta_nl - theta_lin| = " << max_diff);
    CHECK(max_diff < 1e-3 * 0.01);  // relative O(theta0^2) ~ 1e-4 of the 0.01 rad start
    CHECK(max_theta <= 0.01 + 1e-12);
    CHECK(std::abs(xa[0]) < 1e-3);  // the loop did stabilise it
  }
}

TEST_CASE("meur: torque is clipped to tau_max", "[physics][plants]") {
  auto lat = make("meur_lateral");
  auto lon = make("meur_longitudinal");
  const State x(4, 0.0);
  CHECK(rhs_of(*lat, x, {100.0}) == rhs_of(*lat, x, {8.0}));
  CHECK(rhs_of(*lon, x, {-100.0}) == rhs_of(*lon, x, {-1.25}));
  CHECK(lat->info().inputs[0].hi == 8.0);
  CHECK(lon->info().inputs[0].hi == 1.25);
  auto lon2 = make("meur_longitudinal", {{"tau_max", "2"}});
  CHECK(lon2->info().inputs[0].hi == 2.0);
  CHECK(rhs_of(*lon2, x, {100.0}) == rhs_of(*lon2, x, {2.0}));
}

// ---------------------------------------------------------------- cartpole (seed 001)

TEST_CASE("cartpole: finite-difference linearisation equals the analytic A, B at upright",
          "[physics][plants]") {
  auto p = make("cartpole");
  const double m = 0.3553, a = 0.42, J = 0.03614, d = 0.005, g = 9.81;
  const double I = a * a * m + J;
  const double A[4][4] = {{0, 1, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 1}, {0, 0, g * m * a / I, -d / I}};
  const double B[4] = {0, 1, 0, m * a / I};
  const Linearisation lin = linearise(*p, State(4, 0.0), {0.0}, 1e-6);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) CHECK(lin.A[i][j] == Approx(A[i][j]).epsilon(1e-8).margin(1e-9));
    CHECK(lin.B[i][0] == Approx(B[i]).epsilon(1e-8).margin(1e-9));
  }
  // eq. (3.1) at a general point, by hand: theta = pi/2, omega = 2, u = 3:
  // omega' = (g m a - 2 d) / I (sin = 1, cos = 0).
  const State dx = rhs_of(*p, {0.1, -0.4, kPi / 2, 2.0}, {3.0});
  CHECK(dx[0] == -0.4);
  CHECK(dx[1] == 3.0);
  CHECK(dx[2] == 2.0);
  CHECK(dx[3] == Approx((g * m * a - 2 * d) / I).epsilon(1e-12));
  // The acceleration is clipped to +-10 m/s^2.
  CHECK(rhs_of(*p, State(4, 0.0), {25.0}) == rhs_of(*p, State(4, 0.0), {10.0}));
}

// ---------------------------------------------------------------- pendulum (seed 000)

TEST_CASE("pendulum: rhs of m l^2 theta'' = -mu omega + m g l sin(theta) + u",
          "[physics][plants]") {
  auto p =
      make("pendulum", {{"m", "2"}, {"l", "0.5"}, {"g", "9.81"}, {"mu", "0.1"}, {"u_max", "5"}});
  // m l^2 = 0.5: theta'' = (-0.1 * 3 + 2 * 9.81 * 0.5 * sin(1) + 1.5) / 0.5.
  const State dx = rhs_of(*p, {1.0, 3.0}, {1.5});
  CHECK(dx[0] == 3.0);
  CHECK(dx[1] == Approx((-0.3 + 9.81 * std::sin(1.0) + 1.5) / 0.5).epsilon(1e-14));
  // Upright is an equilibrium; hanging (theta = pi) too; the torque is clipped to 5 N m.
  auto q = make("pendulum");
  CHECK(rhs_of(*q, {0.0, 0.0}, {0.0})[1] == 0.0);
  CHECK(rhs_of(*q, {kPi, 0.0}, {0.0})[1] == Approx(0.0).margin(1e-14));
  CHECK(rhs_of(*q, {0.0, 0.0}, {9.0}) == rhs_of(*q, {0.0, 0.0}, {5.0}));
  // u_max = 5 < m g l: the torque alone cannot hold the pendulum horizontal (swing-up needed).
  CHECK(rhs_of(*q, {kPi / 2, 0.0}, {-5.0})[1] > 0.0);
}

// ---------------------------------------------------------------- pendulum_gym

TEST_CASE("pendulum_gym: steps match Gymnasium Pendulum-v1 worked by hand", "[physics][plants]") {
  auto p = make("pendulum_gym");
  CHECK(p->info().discrete);
  CHECK(p->info().default_integrator == "discrete");
  CHECK(p->info().default_dt == 0.05);
  State x = {1.0, 0.5}, next(2);
  const double dt = 0.05;
  // Step 1 by hand: omega' = 0.5 + (15 sin 1 + 3 * 0.5) * 0.05 = 0.5 + 14.122 * 0.05 = 1.20610,
  // theta' = 1 + 1.20610 * 0.05 = 1.06031.
  // Step 3 asks 3.0 and step 4 asks -7.0: both are clipped to +-2 N m.
  const double u[5] = {0.5, -1.5, 3.0, -7.0, 0.0};
  const double expect[5][2] = {{1.0603051619302961, 1.2061032386059223},
                               {1.142079247368304, 1.635481708760154},
                               {1.2729595758174566, 2.6176065689830548},
                               {1.4246889119081456, 3.0345867218137785},
                               {1.6135186962271504, 3.776595686380095}};
  for (int k = 0; k < 5; ++k) {
    p->discrete_step(x.data(), &u[k], dt, next.data());
    CHECK(next[0] == Approx(expect[k][0]).epsilon(1e-14));
    CHECK(next[1] == Approx(expect[k][1]).epsilon(1e-14));
    x = next;
  }
  // Torque clip: -7 gives exactly what -2 gives.
  State a(2), b(2);
  const double big = -7.0, lim = -2.0;
  p->discrete_step(x.data(), &big, dt, a.data());
  p->discrete_step(x.data(), &lim, dt, b.data());
  CHECK(a == b);
  // Speed clip: theta = pi/2, omega = 7.9, u = 2: 7.9 + (15 + 6) * 0.05 = 8.95 -> 8, and the
  // angle moves with the clipped speed: pi/2 + 8 * 0.05 = pi/2 + 0.4.
  x = {kPi / 2, 7.9};
  const double two = 2.0;
  p->discrete_step(x.data(), &two, dt, next.data());
  CHECK(next[1] == 8.0);
  CHECK(next[0] == Approx(kPi / 2 + 0.4).epsilon(1e-15));
  x = next;
  p->discrete_step(x.data(), &two, dt, next.data());
  CHECK(next[1] == 8.0);
  CHECK(next[0] == Approx(kPi / 2 + 0.8).epsilon(1e-15));
  // Negative speed clip with a torque clip: -7.8 + (15 sin(-2) - 6) * 0.05 = -8.78 -> -8.
  x = {-2.0, -7.8};
  const double neg = -5.0;
  p->discrete_step(x.data(), &neg, dt, next.data());
  CHECK(next[1] == -8.0);
  CHECK(next[0] == Approx(-2.4).epsilon(1e-15));
  // The angle is not wrapped (Gymnasium keeps the raw angle).
  x = {3.1, 8.0};
  p->discrete_step(x.data(), &two, dt, next.data());
  CHECK(next[0] > kPi);
}

TEST_CASE("pendulum_gym: rhs is refused", "[physics][plants]") {
  auto p = make("pendulum_gym");
  State dx(2);
  const State x = {0.0, 0.0};
  const double u = 0.0;
  CHECK_THROWS_AS(p->rhs(0.0, x.data(), &u, dx.data()), std::logic_error);
  // A continuous plant has no discrete map.
  auto c = make("cartpole");
  State x4(4, 0.0), n4(4);
  CHECK_THROWS_AS(c->discrete_step(x4.data(), &u, 0.02, n4.data()), std::logic_error);
}

// ---------------------------------------------------------------- registry

TEST_CASE("plant registry: sorted, unique, self-consistent", "[unit][plants]") {
  const auto& reg = rlx::plant_registry();
  std::vector<std::string> names;
  for (const auto& e : reg) names.push_back(e.info().name);
  CHECK(std::is_sorted(names.begin(), names.end()));
  CHECK(std::set<std::string>(names.begin(), names.end()).size() == names.size());
  const std::vector<std::string> expected = {"cartpole", "cartpole_gym", "continuum3",
                                             "crane",    "meur_lateral", "meur_longitudinal",
                                             "pendulum", "pendulum_gym", "robot_leg"};
  CHECK(names == expected);

  const std::set<std::string> methods = {"euler", "rk4",         "dp45",
                                         "cvode", "cvode_adams", "discrete"};
  for (const auto& e : reg) {
    const rlx::PlantInfo& info = e.info();
    INFO("plant " << info.name);
    CHECK(&rlx::find_plant(info.name) == &e);
    CHECK(methods.count(info.default_integrator) == 1);
    CHECK(info.discrete == (info.default_integrator == "discrete"));
    CHECK(info.default_dt > 0.0);
    CHECK(info.default_substeps >= 1);
    CHECK(!info.summary.empty());
    CHECK(!info.equation.empty());
    CHECK(!info.assumptions.empty());
    CHECK(!info.states.empty());
    CHECK(!info.inputs.empty());
    std::set<std::string> seen;
    for (const auto& q : info.states) CHECK(seen.insert(q.name).second);
    for (const auto& q : info.inputs) CHECK(seen.insert(q.name).second);
    for (const auto& q : info.inputs) CHECK(q.lo < q.hi);
    rlx::OptionValues defaults;
    for (const auto& s : info.params) {
      CHECK(!s.doc.empty());
      CHECK(!s.default_value.empty());
      if (s.kind == rlx::OptionKind::number) {
        CHECK(std::stod(s.default_value) >= s.lo);
        CHECK(std::stod(s.default_value) <= s.hi);
      }
      defaults.emplace_back(s.name, s.default_value);
    }
    auto plant = e.make({});
    CHECK(plant->param_values() == defaults);
    CHECK(plant->info().name == info.name);
    CHECK(plant->n_states() == static_cast<int>(info.states.size()));
    CHECK(plant->n_inputs() == static_cast<int>(info.inputs.size()));
    // An unknown name and an out-of-range value are refused, naming the plant and parameter.
    CHECK_THROWS_WITH(e.make({{"no_such", "1"}}),
                      Catch::Contains(info.name) && Catch::Contains("'no_such'"));
    const std::string bad = rlx::format_number(info.params[0].hi * 2 + 1);
    CHECK_THROWS_WITH(e.make({{info.params[0].name, bad}}),
                      Catch::Contains(bad) && Catch::Contains("out of range"));
  }
}

TEST_CASE("plant registry: unknown names suggest the nearest and list all", "[unit][plants]") {
  CHECK_THROWS_AS(rlx::find_plant("cartpol"), std::invalid_argument);
  CHECK_THROWS_WITH(rlx::find_plant("cartpol"),
                    Catch::Contains("unknown plant 'cartpol'") &&
                        Catch::Contains("did you mean 'cartpole'") &&
                        Catch::Contains("cartpole, cartpole_gym, continuum3, crane, meur_lateral, "
                                        "meur_longitudinal, pendulum, pendulum_gym"));
  CHECK_THROWS_WITH(rlx::find_plant("meur_lateal"), Catch::Contains("did you mean 'meur_lateral'"));
  CHECK_THROWS_WITH(rlx::find_plant("pendulum-gym"),
                    Catch::Contains("did you mean 'pendulum_gym'"));
}

TEST_CASE("plant params: flags, ranges and instance bounds", "[unit][plants]") {
  const rlx::PlantEntry& lat = rlx::find_plant("meur_lateral");
  CHECK_THROWS_WITH(lat.make({{"lnear", "1"}}),
                    Catch::Contains("'lnear'") && Catch::Contains("did you mean 'linear'"));
  CHECK_THROWS_WITH(lat.make({{"linear", "0.5"}}),
                    Catch::Contains("'0.5'") && Catch::Contains("true or false"));
  try {
    rlx::find_plant("cartpole").make({{"d", "-1"}});
    FAIL("d = -1 accepted");
  } catch (const rlx::ConfigError& e) {
    CHECK(e.key() == "plant.params.d");
  }
  // Cross-parameter checks name a parameter too.
  try {
    make("continuum3", {{"kappa_min", "5"}, {"kappa_max", "5"}});
    FAIL("kappa_min = kappa_max accepted");
  } catch (const rlx::ConfigError& e) {
    CHECK(e.key() == "plant.params.kappa_max");
  }
  // An instance carries its own values and its info the bounds its parameters imply.
  auto c = make("continuum3", {{"kappa_min", "5"}, {"kappa_max", "15"}, {"rate_max", "0.5"}});
  CHECK(c->info().states[0].lo == 5.0);
  CHECK(c->info().states[2].hi == 15.0);
  CHECK(c->info().inputs[1].hi == 0.5);
  CHECK(c->param_values()[1] == std::pair<std::string, std::string>("kappa_min", "5"));
  CHECK(rlx::find_plant("continuum3").info().params[1].default_value == "4");  // registry unchanged
  auto g = make("pendulum_gym", {{"max_speed", "6"}, {"max_torque", "3"}});
  CHECK(g->info().states[1].hi == 6.0);
  CHECK(g->info().inputs[0].lo == -3.0);
}
