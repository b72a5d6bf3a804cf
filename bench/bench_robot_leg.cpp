// Microseconds per control step of the MuJoCo stand-up robot (plants/robot_leg/, default
// parameters: 0.01 s control period = 10 MuJoCo steps of 1 ms): the plant alone lying on the
// floor at zero torque (every link in contact), the plant under random full-range torques
// (flailing, contacts coming and going), the outputs (kinematics and the floor-contact flags,
// once per env step), and a full env step (plant, outputs, observation) with random actions,
// reset to lying when the head has been up or after 20 s.
// Run: build/bench_robot_leg
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "core/env/env.hpp"
#include "core/random/distribution.hpp"
#include "core/random/rng.hpp"
#include "core/sim/integrator.hpp"
#include "plants/robot_leg/robot_leg.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> lying(const rlx::RobotLeg& leg) {
  std::vector<double> x(static_cast<std::size_t>(leg.n_states()), 0.0);
  x[static_cast<std::size_t>(leg.layout().phi)] = kPi / 2;
  leg.complete_state(x.data());
  return x;
}

void plant_lying_still(benchmark::State& state) {
  const rlx::RobotLeg leg;
  auto ws = leg.make_workspace();
  std::vector<double> x = lying(leg), next(x.size());
  const double u[2] = {0, 0};
  for (auto _ : state) {
    leg.discrete_step_with(ws.get(), x.data(), u, 0.01, next.data());
    x.swap(next);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(plant_lying_still)->Unit(benchmark::kMicrosecond);

void plant_random_torques(benchmark::State& state) {
  const rlx::RobotLeg leg;
  auto ws = leg.make_workspace();
  const std::vector<double> start = lying(leg);
  std::vector<double> x = start, next(x.size());
  rlx::Rng rng(0);
  double u[2] = {0, 0};
  int k = 0;
  for (auto _ : state) {
    if (k % 20 == 0)  // held 0.2 s, so the joints reach their stops
      for (double& v : u) v = rng.uniform(-3.0, 3.0);
    leg.discrete_step_with(ws.get(), x.data(), u, 0.01, next.data());
    x.swap(next);
    if (++k == 2000) {
      x = start;
      k = 0;
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(plant_random_torques)->Unit(benchmark::kMicrosecond);

void plant_outputs(benchmark::State& state) {
  const rlx::RobotLeg leg;
  auto ws = leg.make_workspace();
  const std::vector<double> x = lying(leg);
  std::vector<double> y(rlx::RobotLeg::kNumOutputs);
  for (auto _ : state) {
    leg.outputs(ws.get(), x.data(), y.data());
    benchmark::DoNotOptimize(y.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(plant_outputs)->Unit(benchmark::kMicrosecond);

void env_random_actions(benchmark::State& state) {
  rlx::EnvConfig cfg;
  cfg.max_steps = 2000;
  cfg.init.emplace_back("phi", rlx::parse_distribution("normal(pi/2, pi/180)"));
  cfg.observe = {"theta0", "theta1", "theta2", "dtheta0", "dtheta1", "dtheta2", "Y / L"};
  cfg.terminate_if = {"t_up > 0.5"};
  auto plant = std::make_unique<rlx::RobotLeg>();
  auto integ = rlx::make_integrator({}, plant->info());
  rlx::Env env(std::move(plant), std::move(integ), 0.01, cfg);
  rlx::Rng rng(0);
  std::vector<double> obs(static_cast<std::size_t>(env.obs_dim())), a(2, 0.0);
  env.reset(rng, obs.data());
  int k = 0;
  for (auto _ : state) {
    if (k++ % 20 == 0)
      for (double& v : a) v = rng.uniform(-1.0, 1.0);
    const rlx::StepResult r = env.step(a.data(), rng, obs.data());
    benchmark::DoNotOptimize(r.reward);
    if (r.done()) env.reset(rng, obs.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(env_random_actions)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
