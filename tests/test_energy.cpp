// Energy conservation of the frictionless, unforced plants under every integrator (Drake's
// energy test, docs/architecture.md, principle 9). The conserved quantities follow from the plants'
// own equations:
//  cartpole, eq. (3.1) with d = 0, u = 0: (J + m a^2) theta'' = g m a sin(theta), so
//    dE/dt = omega ((J + m a^2) theta'' - m g a sin(theta)) = 0 for
//    E = 0.5 (J + m a^2) omega^2 + m g a cos(theta) (the cart moves at constant v and drops
//    out: its acceleration is the input, not a dynamic of the model);
//  pendulum, mu = 0, u = 0: E = 0.5 m l^2 omega^2 + m g l cos(theta);
//  MEUR, tau = 0: T + V of 002 (2.5)-(2.6) and (2.18)-(2.19), which checks that the mass
//    matrices solved in plants/ are those of the Lagrangians.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/sim/integrator.hpp"
#include "plants/registry.hpp"

namespace {

using State = std::vector<double>;
using Energy = std::function<double(const State&)>;

struct Drift {
  double max_rel = 0.0;  // max |E(t) - E(0)| / scale over the run
  long rhs_evals = 0;
};

// Advances `x` over `seconds` in control periods of `dt` with the input held at zero.
Drift energy_drift(const rlx::Plant& plant, rlx::Integrator& integ, State x, double dt,
                   double seconds, const Energy& energy, double scale) {
  const State u(plant.n_inputs(), 0.0);
  const double e0 = energy(x);
  Drift d;
  const int steps = static_cast<int>(std::lround(seconds / dt));
  integ.reset();
  for (int k = 0; k < steps; ++k) {
    integ.advance(plant, k * dt, dt, u.data(), x.data());
    d.max_rel = std::max(d.max_rel, std::abs(energy(x) - e0) / scale);
  }
  d.rhs_evals = integ.stats().rhs_evals;
  return d;
}

// Explicit Euler is not symplectic: the energy of an oscillation grows every step by a factor
// ~(1 + (w h)^2). At the control period h = 20 ms it gains 90 % (pendulum) to 170 % (cart-pole)
// over 10 s, which would hide any error, so it runs with 20 substeps (h = 1 ms) here, and its
// first-order convergence is checked separately below.
constexpr int kEulerSubsteps = 20;

rlx::IntegratorConfig config_for(const std::string& method) {
  rlx::IntegratorConfig cfg;
  cfg.method = method;
  cfg.rtol = 1e-8;
  cfg.atol = 1e-10;
  if (method == "euler") cfg.substeps = kEulerSubsteps;
  return cfg;
}

// Bounds on the relative energy drift over 10 s. Measured (cart-pole / pendulum): rk4 with one
// 20 ms step 6.1e-7 / 4.8e-7; dp45 at rtol 1e-8 1.9e-8 / 6.0e-9; CVODE BDF at rtol 1e-8
// 1.3e-5 / 1.0e-5 and Adams 4.5e-6 / 4.3e-6 (CVODE restarts at order 1 each control period,
// and its global error there is ~1000 rtol: 1.7e-3 at rtol 1e-6, 5.5e-8 at rtol 1e-10).
double tolerance(const std::string& method) {
  static const std::map<std::string, double> tol = {
      {"euler", 0.2}, {"rk4", 2e-6}, {"dp45", 2e-7}, {"cvode", 5e-5}, {"cvode_adams", 2e-5}};
  return tol.at(method);
}

std::unique_ptr<rlx::Plant> make_plant(const std::string& name,
                                       std::initializer_list<std::pair<std::string, double>> p) {
  rlx::OptionValues values;
  for (const auto& [k, v] : p) values.emplace_back(k, rlx::format_number(v));
  return rlx::find_plant(name).make(values);
}

void check_all_integrators(const rlx::Plant& plant, const State& x0, double dt,
                           const Energy& energy, double scale) {
  int tested = 0;
  for (const rlx::IntegratorEntry& entry : rlx::integrator_registry()) {
    if (entry.name == "discrete") continue;  // only for discrete-map plants
    auto integ = rlx::make_integrator(config_for(entry.name), plant.info());
    const Drift d = energy_drift(plant, *integ, x0, dt, 10.0, energy, scale);
    INFO(plant.info().name << " / " << entry.name << ": max relative energy drift over 10 s = "
                           << d.max_rel << " (" << d.rhs_evals << " rhs evaluations)");
    CHECK(d.max_rel < tolerance(entry.name));
    CHECK(d.rhs_evals > 0);
    ++tested;
  }
  CHECK(tested >= 5);
}

}  // namespace

TEST_CASE("energy: frictionless cart-pole conserves E under every integrator", "[physics]") {
  const double m = 0.3553, a = 0.42, J = 0.03614, g = 9.81;
  auto plant = make_plant("cartpole", {{"d", 0.0}});
  const Energy energy = [&](const State& x) {
    return 0.5 * (J + m * a * a) * x[3] * x[3] + m * g * a * std::cos(x[2]);
  };
  // A wide swing about the hanging position (amplitude ~1.1 rad), cart drifting at 0.3 m/s.
  check_all_integrators(*plant, {0.0, 0.3, 2.0, 0.0}, 0.02, energy, m * g * a);
}

TEST_CASE("energy: frictionless pendulum conserves E under every integrator", "[physics]") {
  auto plant = make_plant("pendulum", {{"mu", 0.0}});
  const double m = 1.0, l = 1.0, g = 9.81;
  const Energy energy = [&](const State& x) {
    return 0.5 * m * l * l * x[1] * x[1] + m * g * l * std::cos(x[0]);
  };
  // Nearly over the top: the fastest motion the swing-up task produces without torque.
  check_all_integrators(*plant, {0.3, 0.0}, 0.02, energy, m * g * l);
}

TEST_CASE("energy: unforced MEUR plants conserve T + V of their Lagrangians", "[physics]") {
  rlx::IntegratorConfig cfg;
  cfg.method = "rk4";
  // 1 ms steps: unforced, the body falls over and swings through at up to 21 rad/s; the drift
  // then falls ~32x per halving of the step (8.9e-5 at 20 substeps, 8.9e-8 at 80).
  cfg.substeps = 100;

  SECTION("lateral, (2.5)-(2.6)") {
    const double m1 = 5.5, m2 = 1.5, J1 = 0.086, J2 = 0.017, L1 = 0.18, L2 = 0.316, g = 9.81;
    auto plant = make_plant("meur_lateral", {});
    const Energy energy = [&](const State& x) {
      const double dth = x[1], dph = x[3];
      const double T = 0.5 * (m1 * L1 * L1 + J1) * dth * dth + 0.5 * m2 * L2 * L2 * dth * dth +
                       0.5 * J2 * (dth * dth + dph * dph + 2 * dth * dph);
      const double V = (m1 * L1 + m2 * L2) * g * std::cos(x[0]);
      return T + V;
    };
    auto integ = rlx::make_integrator(cfg, plant->info());
    const Drift d = energy_drift(*plant, *integ, {0.2, 0.0, 0.0, 3.0}, 0.1, 10.0, energy,
                                 (m1 * L1 + m2 * L2) * g);
    INFO("meur_lateral rk4 x100: max relative drift " << d.max_rel);
    CHECK(d.max_rel < 1e-6);
  }
  SECTION("longitudinal, (2.18)-(2.19)") {
    const double m3 = 0.115, m4 = 7.0, J3 = 0.0001, J4 = 0.122, L4 = 0.21, r = 0.05, g = 9.81;
    auto plant = make_plant("meur_longitudinal", {});
    const Energy energy = [&](const State& x) {
      const double dth = x[1], s = x[3] + x[1];  // s = phi_dw' + theta_p'
      const double T =
          0.5 * (m3 * r * r + J3) * s * s +
          0.5 * m4 * (r * r * s * s + L4 * L4 * dth * dth + 2 * r * L4 * s * dth * std::cos(x[0])) +
          0.5 * J4 * dth * dth;
      const double V = m3 * g * r + m4 * g * r + m4 * g * L4 * std::cos(x[0]);
      return T + V;
    };
    auto integ = rlx::make_integrator(cfg, plant->info());
    const Drift d =
        energy_drift(*plant, *integ, {0.2, 0.0, 0.0, 3.0}, 0.1, 10.0, energy, m4 * g * L4);
    INFO("meur_longitudinal rk4 x100: max relative drift " << d.max_rel);
    CHECK(d.max_rel < 1e-6);
  }
}

TEST_CASE("energy: explicit Euler's drift is first order in the step", "[physics]") {
  auto plant = make_plant("pendulum", {{"mu", 0.0}});
  const Energy energy = [](const State& x) { return 0.5 * x[1] * x[1] + 9.81 * std::cos(x[0]); };
  double drift[2];
  for (int k = 0; k < 2; ++k) {
    rlx::IntegratorConfig cfg = config_for("euler");
    cfg.substeps = kEulerSubsteps << k;
    auto integ = rlx::make_integrator(cfg, plant->info());
    // A moderate swing (amplitude ~1.1 rad about hanging): far from the separatrix, where
    // the drift would change the motion itself.
    drift[k] = energy_drift(*plant, *integ, {2.0, 0.0}, 0.02, 10.0, energy, 9.81).max_rel;
  }
  INFO("euler drift at h = 1 ms: " << drift[0] << ", at 0.5 ms: " << drift[1]);
  CHECK(drift[0] / drift[1] == Approx(2.0).epsilon(0.1));
}

TEST_CASE("energy: friction dissipates", "[physics]") {
  // With the seed's friction the same runs lose energy monotonically (a sign check on d, mu).
  auto cp = rlx::find_plant("cartpole").make({});
  const double m = 0.3553, a = 0.42, J = 0.03614, g = 9.81;
  auto integ = rlx::make_integrator(config_for("rk4"), cp->info());
  State x = {0.0, 0.0, 2.0, 0.0};
  const State u = {0.0};
  auto energy = [&](const State& s) {
    return 0.5 * (J + m * a * a) * s[3] * s[3] + m * g * a * std::cos(s[2]);
  };
  double e_prev = energy(x);
  const double e0 = e_prev;
  for (int k = 0; k < 500; ++k) {
    integ->advance(*cp, k * 0.02, 0.02, u.data(), x.data());
    const double e = energy(x);
    CHECK(e <= e_prev + 1e-9);
    e_prev = e;
  }
  CHECK(e_prev < e0 - 1e-3);
}
