// The shipped scenarios, end to end: each one builds (every formula compiles), and the
// scripted controllers of `rlx simulate` stabilise the plants the issue names.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "results/eval/simulate.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/grid.hpp"
#include "tests/cli_helpers.hpp"

using namespace rlx;
using rlx::test::run_rlx;

namespace {

std::string scenario_path(const std::string& rel) {
  return std::string(RLX_SOURCE_DIR) + "/scenarios/" + rel;
}

int state_index(const Env& env, const std::string& name) {
  const auto& st = env.plant().info().states;
  for (std::size_t i = 0; i < st.size(); ++i)
    if (st[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

TEST_CASE("every shipped scenario builds its env", "[unit][scenarios]") {
  int count = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(std::string(RLX_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string path = entry.path().string();
    INFO(path);
    if (is_grid_file(path)) continue;  // a sweep grid (tests/test_sweep.cpp)
    const Scenario s = load_scenario(path);
    auto env = make_env(s);
    Rng rng(0);
    std::vector<double> obs(static_cast<std::size_t>(env->obs_dim()));
    std::vector<double> a(static_cast<std::size_t>(env->act_dim()), 0.0);
    env->reset(rng, obs.data());
    for (int k = 0; k < 10; ++k) {
      const StepResult r = env->step(a.data(), rng, obs.data());
      CHECK(std::isfinite(r.reward));
      for (double o : obs) CHECK(std::isfinite(o));
      if (r.done()) break;
    }
    ++count;
  }
  CHECK(count >= 9);
}

TEST_CASE("LQR from the linearisation stabilises the upright cart-pole from 0.1 rad",
          "[physics][lqr]") {
  const Scenario s = load_scenario(scenario_path("cartpole/balance.yaml"),
                                   {"env.init.theta=0.1", "env.max_steps=500"});
  SimulateOptions opt;
  opt.policy = "lqr";
  const SimulateResult r = simulate(s, opt);
  CHECK(r.failure.empty());
  CHECK_FALSE(r.terminated);
  CHECK(r.steps == 500);
  REQUIRE(r.final_state.size() == 4);
  CHECK(std::abs(r.final_state[2]) < 1e-3);  // theta
  CHECK(std::abs(r.final_state[0]) < 1e-2);  // x back near the origin
}

TEST_CASE("LQR stabilises both MEUR plants from 0.2 rad, nonlinear and linear", "[physics][lqr]") {
  for (const std::string linear : {"false", "true"}) {
    for (const auto& [file, angle] : {std::pair{"meur/lateral.yaml", "theta_r"},
                                      std::pair{"meur/longitudinal.yaml", "theta_p"}}) {
      INFO(file << " linear=" << linear);
      const Scenario s = load_scenario(
          scenario_path(file),
          {std::string("env.init.") + angle + "=0.2", "plant.params.linear=" + linear});
      SimulateOptions opt;
      opt.policy = "lqr";
      opt.steps = 200;  // 20 s at 0.1 s
      const SimulateResult r = simulate(s, opt);
      CHECK(r.failure.empty());
      CHECK_FALSE(r.terminated);
      auto env = make_env(s);
      const int idx = state_index(*env, angle);
      REQUIRE(idx >= 0);
      CHECK(std::abs(r.final_state[static_cast<std::size_t>(idx)]) < 1e-3);
    }
  }
}

TEST_CASE("simulate writes time, state, input, reward and observation columns",
          "[unit][scenarios]") {
  const Scenario s = load_scenario(scenario_path("pendulum/gym.yaml"));
  SimulateOptions opt;
  opt.policy = "random";
  opt.steps = 5;
  opt.seed = 3;
  const SimulateResult r = simulate(s, opt);
  std::istringstream in(r.csv);
  std::string header;
  std::getline(in, header);
  CHECK(header == "t,theta,omega,u,reward,obs:cos(theta),obs:sin(theta),obs:omega");
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  CHECK(rows == 6);  // t0 .. t5
  // Same seed, same bytes.
  CHECK(simulate(s, opt).csv == r.csv);
}

TEST_CASE("rlx exits 2 on bad input and writes nothing", "[unit][cli]") {
  const rlx::test::TempDir dir("cli_test");
  std::filesystem::create_directories(dir);
  const auto bad = dir / "bad.yaml";
  {
    std::ofstream f(bad);
    f << "name: bad\nplant:\n  type: cartpol\n";
  }
  std::string out;
  CHECK(run_rlx("validate " + bad.string(), out) == 2);
  CHECK_THAT(out, Catch::Contains("bad.yaml:3"));
  CHECK_THAT(out, Catch::Contains("did you mean 'cartpole'"));

  const auto traj = dir / "traj.csv";
  std::filesystem::remove(traj);
  CHECK(run_rlx("simulate " + bad.string() + " --out " + traj.string(), out) == 2);
  CHECK_FALSE(std::filesystem::exists(traj));

  CHECK(run_rlx("simulate " + scenario_path("cartpole/balance.yaml") +
                    " --set env.init.thta=0.1 --out " + traj.string(),
                out) == 2);
  CHECK_THAT(out, Catch::Contains("did you mean 'theta'"));
  CHECK_FALSE(std::filesystem::exists(traj));

  CHECK(run_rlx("validate " + (dir / "missing.yaml").string(), out) == 2);
  CHECK(run_rlx("validate " + scenario_path("cartpole/balance.yaml"), out) == 0);
  CHECK(run_rlx("simulate " + scenario_path("cartpole/balance.yaml") +
                    " --policy lqr --steps 50 --out " + traj.string(),
                out) == 0);
  CHECK(std::filesystem::exists(traj));
  CHECK(run_rlx("list plants cartpole", out) == 0);
  CHECK_THAT(out, Catch::Contains("3.1"));
  CHECK(run_rlx("list plants cartpol", out) == 2);

  // rlx diff: 0 when equal, 1 with each difference printed, 2 for a missing file.
  const auto a = dir / "a.csv", b = dir / "b.csv";
  std::ofstream(a) << "seed,return,wall_s\n0,-150,1.0\n1,-160,2.0\n";
  std::ofstream(b) << "seed,return,wall_s\n1,-160,7.0\n0,-150,3.0\n";
  CHECK(run_rlx("diff " + a.string() + " " + b.string() + " --key seed", out) == 0);
  CHECK(run_rlx("diff " + a.string() + " " + b.string(), out) == 1);
  CHECK_THAT(out, Catch::Contains("row 1: return"));
  CHECK(run_rlx("diff " + a.string() + " " + (dir / "none.csv").string(), out) == 2);
}
