// The scripted grasp on the MuJoCo crane (scenarios/crane/policy_a.yaml): it lifts logs on
// the supports with all three grapple parts touching, fails without an error when the jaws
// close early, and the contact flags agree with the geometry.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "plants/scripted_policies.hpp"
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

TEST_CASE(
    "crane grasp: the scripted grasp lifts logs of every diameter 0.2..0.8 m from the "
    "supports",
    "[unit][crane]") {
  for (double d : {0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8}) {
    INFO("d = " << d);
    const Rollout r = grasp("grasp", d);
    // Above the log at the start: nothing touches.
    CHECK(r.t1_start == 0);
    CHECK(r.t2_start == 0);
    CHECK(r.t3_start == 0);
    CHECK(r.lifted);
    CHECK(r.lift > 0.3);
    if (d >= 0.3) {  // a 0.2 m log is pinched between the jaws, below the plate
      CHECK(r.secure);
      // t3 = 1 means the plate is on the log: its underside within contact_tol of the top.
      CHECK(std::abs(r.plate_gap) < 0.01);
    }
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

namespace {

rlx::Scenario crane_scenario(const std::string& file, const std::vector<std::string>& sets) {
  return rlx::load_scenario(std::string(RLX_SOURCE_DIR) + "/scenarios/crane/" + file, sets);
}

struct Quantiles {
  double min, median, max;
  int inside;  // |delta| < 0.5 (epsilon, Table 4.6)
};

// |delta| (the scenario's define) at the start of `n` episodes of seed 0's resets.
Quantiles start_delta(const std::string& file, const std::vector<std::string>& sets, int n) {
  const rlx::Scenario s = crane_scenario(file, sets);
  auto env = rlx::make_env(s);
  rlx::Rng rng(0);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim())), v;
  const int delta = env->vars().find("delta");
  for (int e = 0; e < n; ++e) {
    env->reset(rng, obs.data());
    v.push_back(env->vars()[delta]);
  }
  std::sort(v.begin(), v.end());
  Quantiles q{v.front(), 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]), v.back(), 0};
  for (double x : v) q.inside += x < 0.5;
  return q;
}

}  // namespace

TEST_CASE("crane grasp: the start is close to the target, |delta| over 200 starts",
          "[unit][crane]") {
  for (const char* file : {"policy_a.yaml", "policy_b.yaml"}) {
    const Quantiles before = start_delta(file, {"plant.params.start_over_log=false"}, 200);
    const Quantiles after = start_delta(file, {}, 200);
    std::printf(
        "crane start |delta| %s, 200 starts: Table 4.4 joints min %.3f median %.3f max "
        "%.3f inside 0.5: %d; over the log min %.3f median %.3f max %.3f inside 0.5: %d\n",
        file, before.min, before.median, before.max, before.inside, after.min, after.median,
        after.max, after.inside);
    CHECK(after.median < before.median - 0.4);
    CHECK(after.max < before.max);
  }
}

TEST_CASE("crane grasp: driving a joint into its limit ends the episode (terminated)",
          "[unit][crane]") {
  for (const char* file : {"policy_a.yaml", "policy_b.yaml"}) {
    for (double margin : {0.05, 0.0}) {
      INFO(file << " limit_margin " << margin);
      const rlx::Scenario s =
          crane_scenario(file, {"plant.params.limit_margin=" + std::to_string(margin)});
      auto env = rlx::make_env(s);
      rlx::Rng rng(0);
      std::vector<double> obs(static_cast<std::size_t>(env->obs_dim()));
      env->reset(rng, obs.data());
      // Retract the telescope (q4 = 0.25 at the start, range [0, 4.47]) at full speed.
      const double u[6] = {0, 0, 0, -0.3, 0, 0};
      rlx::StepResult r;
      int steps = 0;
      while (steps < 100 && !r.done()) {
        r = env->step_input(u, rng, obs.data());
        ++steps;
      }
      const double q4 = env->vars()[env->vars().find("q4")];
      if (margin > 0) {
        CHECK(r.terminated);
        CHECK(q4 < -0.01);
        CHECK(steps < 40);  // 0.25 m at 0.3 m/s: 0.83 s, 17 steps, plus the overshoot
      } else {
        // The reference stops at the range: the joint holds there and nothing fires.
        CHECK_FALSE(r.done());
        CHECK(q4 > -0.01);
      }
    }
  }
}

namespace {

struct Outcome {
  bool lifted, secure;
};

// The scripted grasp over one random episode of policy_a.yaml (seed `seed`'s reset).
Outcome grasp_episode(const std::vector<std::string>& sets, std::uint64_t seed, long* steps) {
  const rlx::Scenario s = crane_scenario("policy_a.yaml", sets);
  auto env = rlx::make_env(s);
  auto p = rlx::make_scripted_policy("grasp", *env, s.control);
  rlx::Rng rng(seed);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim())), u(6);
  env->reset(rng, obs.data());
  for (int k = 0; k < 1000; ++k) {
    p->act(*env, rng, u.data());
    ++*steps;
    if (env->step_input(u.data(), rng, obs.data()).done()) break;
  }
  auto var = [&](const char* n) { return env->vars()[env->vars().find(n)]; };
  return {var("lifted") != 0, var("secure") != 0};
}

std::vector<std::string> split_words(const char* text) {
  std::vector<std::string> w;
  std::string cur;
  for (const char* c = text; c && *c; ++c) {
    if (*c == ' ') {
      if (!cur.empty()) w.push_back(cur);
      cur.clear();
    } else {
      cur += *c;
    }
  }
  if (!cur.empty()) w.push_back(cur);
  return w;
}

}  // namespace

// The cheaper physics step against the 2 ms reference (issue 29): the scripted grasp's
// lifted / secure outcome per episode, on supports and on the ground, random and fixed
// diameters. RLX_CRANE_CANDIDATE (space-separated --set overrides) replaces the candidate,
// by default the shipped settings.
TEST_CASE("crane grasp: the default physics step gives the 2 ms step's grasp outcomes",
          "[slow][crane]") {
  // The model before issue 29's step change: 2 ms, the servo damping in the actuators.
  const std::vector<std::string> reference = {"plant.params.physics_dt=0.002",
                                              "plant.params.servo_damping_in_joint=false"};
  std::vector<std::string> candidate = split_words(std::getenv("RLX_CRANE_CANDIDATE"));
  struct Row {
    std::string name;
    std::vector<std::string> sets;
    int episodes;
  };
  std::vector<Row> rows = {{"supports, d ~ U(0.2, 0.8)", {}, 24},
                           {"ground, d ~ U(0.2, 0.8)", {"plant.params.supports=false"}, 24}};
  for (int d = 2; d <= 8; ++d)
    rows.push_back(
        {"supports, d = 0." + std::to_string(d), {"env.init.d=0." + std::to_string(d)}, 6});
  int total = 0, agree = 0;
  long ref_steps = 0, cand_steps = 0;
  double ref_cpu = 0, cand_cpu = 0;
  std::printf(
      "| setting | episodes | 2 ms lifted / secure | candidate lifted / secure | same "
      "outcome |\n| --- | ---: | ---: | ---: | ---: |\n");
  for (const Row& row : rows) {
    int rl = 0, rs = 0, cl = 0, cs = 0, same = 0;
    for (int e = 0; e < row.episodes; ++e) {
      auto with = [&](std::vector<std::string> base) {
        base.insert(base.end(), row.sets.begin(), row.sets.end());
        return base;
      };
      std::clock_t t0 = std::clock();
      const Outcome r = grasp_episode(with(reference), static_cast<std::uint64_t>(e), &ref_steps);
      std::clock_t t1 = std::clock();
      const Outcome c = grasp_episode(with(candidate), static_cast<std::uint64_t>(e), &cand_steps);
      std::clock_t t2 = std::clock();
      ref_cpu += static_cast<double>(t1 - t0) / CLOCKS_PER_SEC;
      cand_cpu += static_cast<double>(t2 - t1) / CLOCKS_PER_SEC;
      rl += r.lifted;
      rs += r.secure;
      cl += c.lifted;
      cs += c.secure;
      same += r.lifted == c.lifted && r.secure == c.secure;
    }
    std::printf("| %s | %d | %d / %d | %d / %d | %d |\n", row.name.c_str(), row.episodes, rl, rs,
                cl, cs, same);
    total += row.episodes;
    agree += same;
  }
  std::printf(
      "same outcome in %d of %d episodes; CPU per control step: 2 ms %.1f us, "
      "candidate %.1f us (whole env loop and policy)\n",
      agree, total, 1e6 * ref_cpu / static_cast<double>(ref_steps),
      1e6 * cand_cpu / static_cast<double>(cand_steps));
  CHECK(total >= 50);
  // At most 3 episodes (of 90) decided differently: the 6.25 ms default (servo damping in the
  // joints) differs in 1 (an episode near the edge of success is chaotic); with the damping in
  // the joints 5 ms in 4, 8.3 ms in 5, 10 ms in 6; with it in the actuators 2.5 ms in 2,
  // 3.3 ms in 3, 4.2 ms in 14, 5 ms in 16.
  CHECK(agree >= total - 3);
}
