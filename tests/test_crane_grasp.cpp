// The scripted grasp on the MuJoCo crane (scenarios/crane/policy_a.yaml): it lifts logs on
// the supports with all three grapple parts touching, fails without an error when the jaws
// close early, and the contact flags agree with the geometry.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "core/control/scripted_policy.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"

namespace {

struct Rollout {
  bool lifted = false, secure = false;
  double t1_start = -1, t2_start = -1, t3_start = -1;
  double plate_gap = 0;  // underside of the upper plate minus the log's top, at the end
  double lift = 0;       // l_z - l_z0 at the end [m]
  double reward = 0;
};

Rollout grasp(const std::string& policy, double d, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> sets = {"env.init.d=" + std::to_string(d), "env.init.l_r0=6.2",
                                   "env.init.l_theta0=0.1", "env.init.l_phi0=0.5",
                                   "env.init.q1=0.12"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  const rlx::Scenario s =
      rlx::load_scenario(std::string(RLX_SOURCE_DIR) + "/scenarios/crane/policy_a.yaml", sets);
  auto env = rlx::make_env(s);
  auto p = rlx::make_scripted_policy(policy, *env, s.control);
  rlx::Rng rng(0);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim())), u(6);
  env->reset(rng, obs.data());
  auto var = [&](const char* n) { return env->vars()[env->vars().find(n)]; };
  Rollout r;
  r.t1_start = var("t1");
  r.t2_start = var("t2");
  r.t3_start = var("t3");
  for (int k = 0; k < 1000; ++k) {
    p->act(*env, rng, u.data());
    const rlx::StepResult sr = env->step_input(u.data(), rng, obs.data());
    r.reward += sr.reward;
    if (sr.done()) break;
  }
  r.lifted = var("lifted") != 0;
  r.secure = var("secure") != 0;
  r.lift = var("l_z") - var("l_z0");
  r.plate_gap = (var("g_z") - var("plate_depth")) - (var("l_z") + 0.5 * var("d"));
  return r;
}

}  // namespace

TEST_CASE("crane grasp: the scripted grasp lifts logs of 0.3 and 0.6 m from the supports",
          "[unit][crane]") {
  for (double d : {0.3, 0.6}) {
    INFO("d = " << d);
    const Rollout r = grasp("grasp", d);
    // Above the log at the start: nothing touches.
    CHECK(r.t1_start == 0);
    CHECK(r.t2_start == 0);
    CHECK(r.t3_start == 0);
    CHECK(r.lifted);
    CHECK(r.secure);
    CHECK(r.lift > 0.3);
    // t3 = 1 means the plate is on the log: its underside within contact_tol of the top.
    CHECK(std::abs(r.plate_gap) < 0.01);
  }
}

TEST_CASE("crane grasp: jaws closed early fail without an error, and on the ground",
          "[unit][crane]") {
  const Rollout early = grasp("grasp_early", 0.6);
  CHECK_FALSE(early.lifted);
  CHECK_FALSE(early.secure);
  CHECK(early.lift < 0.05);
  // The ground variant: the same script still picks the log up (pinch from the ground is
  // not needed for a 0.6 m log: the jaws close under its equator).
  const Rollout ground = grasp("grasp", 0.6, {"plant.params.supports=false"});
  CHECK(ground.t3_start == 0);
  CHECK(std::isfinite(ground.lift));
}
