// ns per 20 ms control step of a cart-pole ODE (seed 001 eq. 3.1, cart driven by its
// acceleration u) for each integrator. A test-local copy of the plant: the real one lives in
// plants/, which core benchmarks must not depend on.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/sim/integrator.hpp"
#include "core/sim/plant.hpp"

namespace {

// x' = v, v' = u, theta' = omega,
// omega' = (g m a sin(theta) - d omega + m a cos(theta) u) / (a^2 m + J).
class CartPole : public rlx::Plant {
 public:
  CartPole() {
    for (const char* s : {"x", "v", "theta", "omega"}) info_.states.push_back({s, "", ""});
    info_.inputs.push_back({"u", "m/s^2", ""});
    info_.name = "bench_cartpole";
    info_.default_integrator = "rk4";
  }
  const rlx::PlantInfo& info() const override { return info_; }
  void rhs(double, const double* x, const double* u, double* dxdt) const override {
    dxdt[0] = x[1];
    dxdt[1] = u[0];
    dxdt[2] = x[3];
    dxdt[3] = (kG * kM * kA * std::sin(x[2]) - kD * x[3] + kM * kA * std::cos(x[2]) * u[0]) /
              (kA * kA * kM + kJ);
  }
  rlx::OptionValues param_values() const override { return {}; }  // none listed in info()

 private:
  static constexpr double kM = 0.3553, kA = 0.42, kJ = 0.03614, kD = 0.005, kG = 9.81;
  rlx::PlantInfo info_;
};

// 500-step episodes from the hanging position under a bang-bang-ish swing-up input, so that
// every step sees an input jump (the case that forces CVODE to restart).
void run_control_steps(benchmark::State& state, const rlx::IntegratorConfig& cfg) {
  const CartPole plant;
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
  const auto& s = integ->stats();
  const double n = static_cast<double>(state.iterations());
  state.counters["rhs/step"] = static_cast<double>(s.rhs_evals) / n;
  state.counters["int_steps/step"] = static_cast<double>(s.steps) / n;
  state.counters["rejected/step"] = static_cast<double>(s.rejected_steps) / n;
}

rlx::IntegratorConfig config(const std::string& method, int substeps = 1, double rtol = 1e-6) {
  rlx::IntegratorConfig cfg;
  cfg.method = method;
  cfg.substeps = substeps;
  cfg.rtol = rtol;
  return cfg;
}

void BM_rk4(benchmark::State& s) { run_control_steps(s, config("rk4", 1)); }
void BM_euler(benchmark::State& s) { run_control_steps(s, config("euler", 1)); }
void BM_dp45(benchmark::State& s) { run_control_steps(s, config("dp45", 0, 1e-6)); }
void BM_cvode(benchmark::State& s) { run_control_steps(s, config("cvode", 0, 1e-6)); }
void BM_cvode_adams(benchmark::State& s) { run_control_steps(s, config("cvode_adams", 0, 1e-6)); }

BENCHMARK(BM_rk4);
BENCHMARK(BM_euler);
BENCHMARK(BM_dp45);
BENCHMARK(BM_cvode);
BENCHMARK(BM_cvode_adams);

}  // namespace

BENCHMARK_MAIN();
