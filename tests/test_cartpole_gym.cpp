// The Gymnasium CartPole-v1 twin (plants/cartpole_gym, scenarios/cartpole/gym.yaml): steps
// against numbers worked out with Gymnasium's own step() equations, and the scenario's reset,
// termination, reward and time limit against a test-local transcription of that step().
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/sim/integrator.hpp"
#include "plants/cartpole_gym.hpp"
#include "plants/registry.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"

using namespace rlx;

namespace {

// gymnasium/envs/classic_control/cartpole.py, CartPoleEnv.step with the default "euler"
// kinematics, written out independently of the plant (as the Python reads).
std::vector<double> gym_step(const std::vector<double>& s, int action) {
  const double gravity = 9.8, masscart = 1.0, masspole = 0.1, length = 0.5, force_mag = 10.0;
  const double tau = 0.02, total_mass = masspole + masscart;
  const double polemass_length = masspole * length;
  const double x = s[0], x_dot = s[1], theta = s[2], theta_dot = s[3];
  const double force = action == 1 ? force_mag : -force_mag;
  const double costheta = std::cos(theta), sintheta = std::sin(theta);
  const double temp = (force + polemass_length * std::pow(theta_dot, 2) * sintheta) / total_mass;
  const double thetaacc = (gravity * sintheta - costheta * temp) /
                          (length * (4.0 / 3.0 - masspole * std::pow(costheta, 2) / total_mass));
  const double xacc = temp - polemass_length * thetaacc * costheta / total_mass;
  return {x + tau * x_dot, x_dot + tau * xacc, theta + tau * theta_dot, theta_dot + tau * thetaacc};
}

std::unique_ptr<Plant> make_gym_plant() {
  const PlantEntry& e = find_plant("cartpole_gym");
  return e.make({});
}

}  // namespace

TEST_CASE("cartpole_gym: metadata is Gymnasium CartPole-v1's", "[physics][plants]") {
  auto p = make_gym_plant();
  const PlantInfo& i = p->info();
  CHECK(i.default_integrator == "euler");
  CHECK(i.default_substeps == 1);
  CHECK(i.default_dt == 0.02);
  REQUIRE(i.states.size() == 4);
  CHECK(i.states[0].name == "x");
  CHECK(i.states[2].name == "theta");
  REQUIRE(i.inputs.size() == 1);
  CHECK(i.inputs[0].lo == -10.0);
  CHECK(i.inputs[0].hi == 10.0);
  const OptionValues expected = {{"gravity", "9.8"},
                                 {"masscart", "1"},
                                 {"masspole", "0.1"},
                                 {"length", "0.5"},
                                 {"force_mag", "10"}};
  CHECK(p->param_values() == expected);
}

TEST_CASE("cartpole_gym: Euler steps equal Gymnasium's, worked out with its equations",
          "[physics][plants]") {
  auto p = make_gym_plant();
  IntegratorConfig ic;
  ic.method = "euler";
  ic.substeps = 1;
  auto integ = make_integrator(ic, p->info());
  // From (0.01, -0.02, 0.03, -0.04), actions 1, 0, 0, 1, 1 (force +10, -10, -10, +10, +10):
  // Gymnasium's step() evaluated in Python double precision (repr of each float).
  const double expected[5][4] = {
      {0.009600000000000001, 0.17467919574755525, 0.0292, -0.3230687179600081},
      {0.013093583914951107, -0.020846120233304483, 0.02273862564079984, -0.021322189539218106},
      {0.012676661510285018, -0.21628666139669434, 0.022312181850015475, 0.2784474166567325},
      {0.00835092828235113, -0.021490000379440544, 0.027881130183150124, -0.007115608467152645},
      {0.00792112827476232, 0.17322123092863484, 0.027738818013807072, -0.29087295230897875},
  };
  const int actions[5] = {1, 0, 0, 1, 1};
  std::vector<double> x = {0.01, -0.02, 0.03, -0.04};
  double t = 0.0;
  for (int k = 0; k < 5; ++k) {
    const double u = actions[k] == 1 ? 10.0 : -10.0;
    integ->advance(*p, t, 0.02, &u, x.data());
    t += 0.02;
    for (int i = 0; i < 4; ++i) {
      INFO("step " << k + 1 << " state " << i);
      // Rounding only (the compiler may fuse a multiply-add that Python rounds twice).
      CHECK(x[static_cast<std::size_t>(i)] == Approx(expected[k][i]).epsilon(1e-13).margin(1e-16));
    }
  }
}

TEST_CASE("cartpole_gym: rhs is the CartPole-v1 ODE and clips the force", "[physics][plants]") {
  auto p = make_gym_plant();
  // Upright and at rest, +10 N: theta_acc = -cos(0) temp / (l (4/3 - m_p / M)) with temp =
  // F / M, M = 1.1; x_acc = temp - m_p l theta_acc / M.
  const double x[4] = {0.0, 0.0, 0.0, 0.0};
  double f[4];
  const double u = 10.0;
  p->rhs(0.0, x, &u, f);
  const double temp = 10.0 / 1.1;
  const double thetaacc = -temp / (0.5 * (4.0 / 3.0 - 0.1 / 1.1));
  CHECK(f[0] == 0.0);
  CHECK(f[2] == 0.0);
  CHECK(f[3] == Approx(thetaacc).epsilon(1e-14));
  CHECK(f[1] == Approx(temp - 0.05 * thetaacc / 1.1).epsilon(1e-14));
  // A pushing cart tips the pole backwards: theta_acc < 0 for F > 0.
  CHECK(f[3] < 0.0);
  double g[4];
  const double big = 50.0;  // clipped to force_mag
  p->rhs(0.0, x, &big, g);
  for (int i = 0; i < 4; ++i) CHECK(g[i] == f[i]);
  // Mirror symmetry: (x, theta, F) -> (-x, -theta, -F) flips every derivative.
  const double s[4] = {0.3, -0.4, 0.1, 0.7}, ms[4] = {-0.3, 0.4, -0.1, -0.7};
  const double up = 3.0, um = -3.0;
  double a[4], b[4];
  p->rhs(0.0, s, &up, a);
  p->rhs(0.0, ms, &um, b);
  for (int i = 0; i < 4; ++i) CHECK(b[i] == Approx(-a[i]).epsilon(1e-15));
}

TEST_CASE("cartpole_gym: gym.yaml resets, rewards, terminates and truncates like CartPole-v1",
          "[physics][plants][scenarios]") {
  const Scenario sc = load_scenario(std::string(RLX_SOURCE_DIR) + "/scenarios/cartpole/gym.yaml");
  auto env = make_env(sc);
  REQUIRE(env->n_discrete_actions() == 2);
  REQUIRE(env->obs_dim() == 4);
  Rng rng(7);
  std::vector<double> obs(4);
  const double theta_limit = 12 * 2 * M_PI / 360;
  int episodes = 0;
  for (int ep = 0; ep < 20; ++ep) {
    env->reset(rng, obs.data());
    for (double v : obs) CHECK(std::abs(v) <= 0.05);  // Gymnasium: uniform(-0.05, 0.05)
    std::vector<double> ref = env->state();
    // A fixed, state-independent action sequence that falls quickly: alternate in runs.
    for (int k = 0;; ++k) {
      const int a = (k / (3 + ep % 4)) % 2;
      const StepResult r = env->step_discrete(a, rng, obs.data());
      ref = gym_step(ref, a);
      for (int i = 0; i < 4; ++i)
        REQUIRE(obs[static_cast<std::size_t>(i)] ==
                Approx(ref[static_cast<std::size_t>(i)]).epsilon(1e-11).margin(1e-14));
      CHECK(r.reward == 1.0);  // the terminating step is rewarded too
      const bool gym_terminated =
          ref[0] < -2.4 || ref[0] > 2.4 || ref[2] < -theta_limit || ref[2] > theta_limit;
      REQUIRE(r.terminated == gym_terminated);
      if (r.done()) {
        CHECK(k + 1 <= 500);
        break;
      }
    }
    ++episodes;
  }
  CHECK(episodes == 20);

  // A balancing controller reaches the 500-step limit: truncated, not terminated.
  env->reset(rng, obs.data());
  StepResult r;
  int steps = 0;
  do {
    // Push toward the side the pole leans to (with a little velocity feedback).
    const double lean = obs[2] + 0.5 * obs[3] + 0.01 * obs[0] + 0.1 * obs[1];
    r = env->step_discrete(lean > 0 ? 1 : 0, rng, obs.data());
    ++steps;
  } while (!r.done());
  CHECK(steps == 500);
  CHECK(r.truncated);
  CHECK_FALSE(r.terminated);
}
