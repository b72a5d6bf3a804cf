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

void bare_integrator(benchmark::State& state, std::string rel, std::vector<std::string> sets) {
  const rlx::Scenario s = load(rel, sets);
  auto plant = rlx::make_plant(s.plant);
  auto integrator = rlx::make_integrator(rlx::resolved_integrator(s.plant), plant->info());
  const double dt = rlx::resolved_dt(s.plant);
  auto env = rlx::make_env(s);
  rlx::Rng rng(0);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim()));
  env->reset(rng, obs.data());
  const std::vector<double> x0 = env->state();
  std::vector<double> x = x0, u(static_cast<std::size_t>(plant->n_inputs()), 0.0);
  int k = 0;
  for (auto _ : state) {
    integrator->advance(*plant, 0.0, dt, u.data(), x.data());
    benchmark::DoNotOptimize(x.data());
    // Same episode length as the env loop so both see the same states.
    if (++k == s.env.max_steps) {
      x = x0;
      k = 0;
      integrator->reset();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

const std::vector<std::string> kRk4 = {"plant.integrator.method=rk4", "plant.integrator.substeps=1"};
const std::vector<std::string> kDp45 = {"plant.integrator.method=dp45", "plant.integrator.rtol=1e-6"};
const std::vector<std::string> kCvode = {"plant.integrator.method=cvode", "plant.integrator.rtol=1e-6"};

}  // namespace

BENCHMARK_CAPTURE(bare_integrator, cartpole_rk4, "cartpole/balance.yaml", kRk4);
BENCHMARK_CAPTURE(env_loop, cartpole_rk4, "cartpole/balance.yaml", kRk4);
BENCHMARK_CAPTURE(bare_integrator, cartpole_dp45, "cartpole/balance.yaml", kDp45);
BENCHMARK_CAPTURE(env_loop, cartpole_dp45, "cartpole/balance.yaml", kDp45);
BENCHMARK_CAPTURE(bare_integrator, cartpole_cvode, "cartpole/balance.yaml", kCvode);
BENCHMARK_CAPTURE(env_loop, cartpole_cvode, "cartpole/balance.yaml", kCvode);
BENCHMARK_CAPTURE(env_loop, cartpole_swingup_dp45, "cartpole/swingup.yaml", std::vector<std::string>{});
BENCHMARK_CAPTURE(env_loop, pendulum_gym, "pendulum/gym.yaml", std::vector<std::string>{});
BENCHMARK_CAPTURE(env_loop, pendulum_doya, "pendulum/swingup.yaml", std::vector<std::string>{});
BENCHMARK_CAPTURE(env_loop, meur_lateral, "meur/lateral.yaml", std::vector<std::string>{});
BENCHMARK_CAPTURE(env_loop, meur_longitudinal, "meur/longitudinal.yaml", std::vector<std::string>{});
BENCHMARK_CAPTURE(env_loop, continuum_r3, "continuum/reach_r3.yaml", std::vector<std::string>{});
BENCHMARK_CAPTURE(env_loop, continuum_r4, "continuum/reach_r4.yaml", std::vector<std::string>{});

BENCHMARK_MAIN();
