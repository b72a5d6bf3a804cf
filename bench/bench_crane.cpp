// Microseconds per control step of the MuJoCo crane (scenarios/crane/policy_a.yaml, default
// settings: 0.05 s control period = 25 physics steps of 2 ms) through the full env loop:
// random set points (the crane moving, the log on its supports), and the scripted grasp
// holding a lifted log (jaw, plate and log contacts every step); and two envs stepped in
// lockstep on one or two threads (`--env-threads`: the pool's cost and what a second core
// buys; the figure is per lockstep step of both envs, wall time).
// Run: build/bench_crane (RLX_CRANE_SET: overrides, below)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "core/learn/worker_pool.hpp"
#include "plants/scripted_policies.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"

#ifndef RLX_SOURCE_DIR
#define RLX_SOURCE_DIR "."
#endif

namespace {

// Extra --set overrides from the environment, space separated, e.g.
// RLX_CRANE_SET="plant.params.physics_dt=0.002 plant.params.rolling_resistance=0" (to time the
// settings before issue 29 against the defaults in one build).
rlx::Scenario policy_a(std::vector<std::string> sets = {}) {
  if (const char* e = std::getenv("RLX_CRANE_SET")) {
    std::istringstream in(e);
    for (std::string w; in >> w;) sets.push_back(w);
  }
  return rlx::load_scenario(std::string(RLX_SOURCE_DIR) + "/scenarios/crane/policy_a.yaml", sets);
}

void random_set_points(benchmark::State& state) {
  const rlx::Scenario s = policy_a();
  auto env = rlx::make_env(s);
  rlx::Rng rng(0);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim()));
  std::vector<double> a(static_cast<std::size_t>(env->act_dim()), 0.0);
  env->reset(rng, obs.data());
  for (auto _ : state) {
    for (double& v : a) v = rng.uniform(-1.0, 1.0);
    const rlx::StepResult r = env->step(a.data(), rng, obs.data());
    benchmark::DoNotOptimize(r.reward);
    if (r.done()) env->reset(rng, obs.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(random_set_points)->Unit(benchmark::kMicrosecond);

// The grasp policy's rollout on a 0.5 m log: the step cost while the log is held (steps
// 400.. of the episode are the lift).
void holding_log(benchmark::State& state) {
  const rlx::Scenario s = policy_a({"env.init.d=0.5"});
  auto env = rlx::make_env(s);
  auto policy = rlx::make_scripted_policy("grasp", *env, s.control);
  rlx::Rng rng(0);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim()));
  std::vector<double> u(static_cast<std::size_t>(env->act_dim()), 0.0);
  env->reset(rng, obs.data());
  for (int k = 0; k < 400; ++k) {
    policy->act(*env, rng, u.data());
    env->step_input(u.data(), rng, obs.data());
  }
  const std::vector<double> held = env->save_state();
  int k = 0;
  for (auto _ : state) {
    policy->act(*env, rng, u.data());
    benchmark::DoNotOptimize(env->step_input(u.data(), rng, obs.data()).reward);
    if (++k == 500) {
      env->load_state(held);
      k = 0;
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(holding_log)->Unit(benchmark::kMicrosecond);

void two_envs(benchmark::State& state) {
  const rlx::Scenario s = policy_a();
  std::vector<std::unique_ptr<rlx::Env>> envs;
  std::vector<rlx::Rng> rngs;
  std::vector<std::vector<double>> obs, act;
  for (int i = 0; i < 2; ++i) {
    envs.push_back(rlx::make_env(s));
    rngs.emplace_back(static_cast<std::uint64_t>(i));
    obs.emplace_back(static_cast<std::size_t>(envs[0]->obs_dim()));
    act.emplace_back(static_cast<std::size_t>(envs[0]->act_dim()), 0.0);
    envs.back()->reset(rngs.back(), obs.back().data());
  }
  rlx::WorkerPool pool(static_cast<int>(state.range(0)));
  const std::function<void(int)> step = [&](int i) {
    const auto k = static_cast<std::size_t>(i);
    for (double& v : act[k]) v = rngs[k].uniform(-1.0, 1.0);
    if (envs[k]->step(act[k].data(), rngs[k], obs[k].data()).done())
      envs[k]->reset(rngs[k], obs[k].data());
  };
  for (auto _ : state) pool.run(2, step);
  state.SetItemsProcessed(2 * state.iterations());  // env steps
}
BENCHMARK(two_envs)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(
    benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
