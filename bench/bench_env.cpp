// Env steps per second through the full loop (observation, reward, termination) with a
// zero policy, beside the bare integrator on the same plant, for each shipped scenario.
// Run: build/bench_env [--benchmark_filter=cartpole]
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"

#ifndef RLX_SOURCE_DIR
#define RLX_SOURCE_DIR "."
#endif

namespace {

rlx::Scenario load(const std::string& rel, const std::vector<std::string>& sets) {
  return rlx::load_scenario(std::string(RLX_SOURCE_DIR) + "/scenarios/" + rel, sets);
}

void env_loop(benchmark::State& state, std::string rel, std::vector<std::string> sets) {
  const rlx::Scenario s = load(rel, sets);
  auto env = rlx::make_env(s);
  rlx::Rng rng(0);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim()));
  std::vector<double> action(static_cast<std::size_t>(env->act_dim()), 0.0);
  env->reset(rng, obs.data());
  for (auto _ : state) {
    const rlx::StepResult r = env->step(action.data(), rng, obs.data());
    benchmark::DoNotOptimize(r.reward);
    if (r.done()) env->reset(rng, obs.data());
  }
  state.SetItemsProcessed(state.iterations());
}

// One control step from each of the states a zero-policy env rollout visits (with its
// resets), so the bare integrator sees the states the env loop sees.
void bare_integrator(benchmark::State& state, std::string rel, std::vector<std::string> sets) {
  const rlx::Scenario s = load(rel, sets);
  auto plant = rlx::make_plant(s.plant);
  auto integrator = rlx::make_integrator(rlx::resolved_integrator(s.plant), plant->info());
  const double dt = rlx::resolved_dt(s.plant);
  auto env = rlx::make_env(s);
  rlx::Rng rng(0);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim()));
  std::vector<double> u(static_cast<std::size_t>(plant->n_inputs()), 0.0);
  std::vector<std::vector<double>> visited;
  env->reset(rng, obs.data());
  for (int k = 0; k < 2000; ++k) {
    visited.push_back(env->state());
    if (env->step_input(u.data(), rng, obs.data()).done()) env->reset(rng, obs.data());
  }
  std::vector<double> x;
  std::size_t k = 0;
  for (auto _ : state) {
    x = visited[k];
    integrator->advance(*plant, 0.0, dt, u.data(), x.data());
    benchmark::DoNotOptimize(x.data());
    if (++k == visited.size()) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

// Every plant under every integrator that applies (bare control step), then the full env
// loop of every shipped scenario with its own integrator; cart-pole also under rk4 and dp45.
int main(int argc, char** argv) {
  const std::vector<std::pair<std::string, std::string>> plants = {
      {"cartpole", "cartpole/balance.yaml"},
      {"pendulum", "pendulum/swingup.yaml"},
      {"meur_lateral", "meur/lateral.yaml"},
      {"meur_longitudinal", "meur/longitudinal.yaml"},
      {"continuum3", "continuum/reach_r3.yaml"}};
  for (const auto& [plant, file] : plants)
    for (const std::string method : {"euler", "rk4", "dp45", "cvode", "cvode_adams"}) {
      std::vector<std::string> sets = {"plant.integrator.method=" + method};
      if (method == "euler" || method == "rk4")
        sets.push_back("plant.integrator.substeps=1");
      else
        sets.push_back("plant.integrator.rtol=1e-6");
      benchmark::RegisterBenchmark(("bare_step/" + plant + "/" + method).c_str(), bare_integrator,
                                   file, sets);
    }
  benchmark::RegisterBenchmark("bare_step/pendulum_gym/discrete", bare_integrator,
                               "pendulum/gym.yaml", std::vector<std::string>{});
  benchmark::RegisterBenchmark(
      "env_loop/cartpole_balance/rk4", env_loop, "cartpole/balance.yaml",
      std::vector<std::string>{"plant.integrator.method=rk4", "plant.integrator.substeps=1"});
  benchmark::RegisterBenchmark(
      "env_loop/cartpole_balance/dp45", env_loop, "cartpole/balance.yaml",
      std::vector<std::string>{"plant.integrator.method=dp45", "plant.integrator.rtol=1e-6"});
  benchmark::RegisterBenchmark(
      "env_loop/cartpole_balance/cvode", env_loop, "cartpole/balance.yaml",
      std::vector<std::string>{"plant.integrator.method=cvode", "plant.integrator.rtol=1e-6"});
  for (const std::string file :
       {"cartpole/swingup.yaml", "pendulum/gym.yaml", "pendulum/swingup.yaml", "meur/lateral.yaml",
        "meur/longitudinal.yaml", "continuum/reach_r3.yaml", "continuum/reach_r4.yaml"})
    benchmark::RegisterBenchmark(("env_loop/" + file).c_str(), env_loop, file,
                                 std::vector<std::string>{});
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
