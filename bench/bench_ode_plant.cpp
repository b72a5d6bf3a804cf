// ns per 20 ms control step of the 001 cart-pole written as an ode plant
// (scenarios/own_plant/cartpole_ode.yaml, formulas evaluated by muParser) against the compiled
// `cartpole` (plants/cartpole.cpp), same integrator, same inputs; and one rhs call of each.
// docs/performance.md reports the ratio.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>

#include "plants/cartpole.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"

namespace {

std::unique_ptr<rlx::Plant> ode_cartpole() {
  const rlx::Scenario s =
      rlx::load_scenario(std::string(RLX_SOURCE_DIR) + "/scenarios/own_plant/cartpole_ode.yaml");
  return rlx::make_plant(s.plant);
}

// 500-step episodes from the hanging position under a swing-up-like input.
void run_steps(benchmark::State& state, const rlx::Plant& plant, const std::string& method) {
  rlx::IntegratorConfig cfg;
  cfg.method = method;
  cfg.substeps = 1;
  auto integ = rlx::make_integrator(cfg, plant.info());
  const double dt = 0.02;
  double x[4] = {0.0, 0.0, std::numbers::pi, 0.0};
  int k = 0;
  for (auto _ : state) {
    const double u = 4.0 * std::sin(0.15 * k) + ((k / 7) % 2 ? 1.5 : -1.5);
    integ->advance(plant, k * dt, dt, &u, x);
    benchmark::DoNotOptimize(x);
    if (++k == 500) {
      k = 0;
      x[0] = x[1] = x[3] = 0.0;
      x[2] = std::numbers::pi;
      integ->reset();
    }
  }
  state.counters["rhs/step"] =
      static_cast<double>(integ->stats().rhs_evals) / static_cast<double>(state.iterations());
}

void run_rhs(benchmark::State& state, const rlx::Plant& plant) {
  double x[4] = {0.1, 0.2, 0.3, 0.4}, f[4];
  const double u = 1.5;
  for (auto _ : state) {
    plant.rhs(0.0, x, &u, f);
    benchmark::DoNotOptimize(f);
    x[2] += 1e-9;
  }
}

void BM_rk4_compiled(benchmark::State& s) { run_steps(s, rlx::CartPole(), "rk4"); }
void BM_rk4_ode(benchmark::State& s) { run_steps(s, *ode_cartpole(), "rk4"); }
void BM_dp45_compiled(benchmark::State& s) { run_steps(s, rlx::CartPole(), "dp45"); }
void BM_dp45_ode(benchmark::State& s) { run_steps(s, *ode_cartpole(), "dp45"); }
void BM_rhs_compiled(benchmark::State& s) { run_rhs(s, rlx::CartPole()); }
void BM_rhs_ode(benchmark::State& s) { run_rhs(s, *ode_cartpole()); }

}  // namespace

BENCHMARK(BM_rk4_compiled);
BENCHMARK(BM_rk4_ode);
BENCHMARK(BM_dp45_compiled);
BENCHMARK(BM_dp45_ode);
BENCHMARK(BM_rhs_compiled);
BENCHMARK(BM_rhs_ode);
BENCHMARK_MAIN();
