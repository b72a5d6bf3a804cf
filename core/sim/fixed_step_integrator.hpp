#pragma once
// Private to core/sim: the fixed-step integrators (explicit Euler, classic RK4), the
// discrete-map pass-through, and the checks every integrator shares. Built through
// make_integrator() (integrator_registry.cpp); nothing outside core/sim includes this.
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/sim/integrator.hpp"

namespace rlx::detail {

// The work buffers were sized from the PlantInfo given to make_integrator(); a different
// plant would overrun them. A period that is not positive is a caller bug.
inline void require_call(const char* method, const Plant& plant, int n, double dt) {
  if (plant.n_states() != n)
    throw std::logic_error(fmt::format("{}: built for {} states, called with plant '{}' of {}",
                                       method, n, plant.info().name, plant.n_states()));
  if (!(dt > 0.0))
    throw std::invalid_argument(fmt::format("{}: control period must be > 0, got {}", method, dt));
}

// A NaN or infinite state fails the trial with a message instead of silently poisoning the
// rest of the episode (integrator.hpp: non-finite state is an IntegrationError).
inline void require_finite(const char* method, const Plant& plant, double t, const double* x,
                           int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]))
      throw IntegrationError(fmt::format("{}: state '{}' of plant '{}' is not finite ({}) at t={}",
                                         method, plant.info().states[i].name, plant.info().name,
                                         x[i], t));
  }
}

}  // namespace rlx::detail

namespace rlx {

// x_{k+1} = x_k + h f(t_k, x_k, u), h = dt / substeps.
class EulerIntegrator final : public Integrator {
 public:
  EulerIntegrator(int n, int substeps);
  void advance(const Plant& plant, double t, double dt, const double* u, double* x) override;
  const IntegratorStats& stats() const override { return stats_; }
  std::string name() const override { return "euler"; }

 private:
  int n_;
  int substeps_;
  std::vector<double> k_;
  IntegratorStats stats_;
};

// Classic fourth-order Runge-Kutta (Kutta 1901), `substeps` equal steps per control period.
class Rk4Integrator final : public Integrator {
 public:
  Rk4Integrator(int n, int substeps);
  void advance(const Plant& plant, double t, double dt, const double* u, double* x) override;
  const IntegratorStats& stats() const override { return stats_; }
  std::string name() const override { return "rk4"; }

 private:
  int n_;
  int substeps_;
  std::vector<double> k1_, k2_, k3_, k4_, tmp_;
  IntegratorStats stats_;
};

// For plants defined by a map x_next = F(x, u, dt) (PlantInfo::discrete): one map per
// control period; counted as one step and no rhs evaluations.
class DiscreteIntegrator final : public Integrator {
 public:
  explicit DiscreteIntegrator(int n) : n_(n), next_(static_cast<std::size_t>(n)) {}
  void advance(const Plant& plant, double t, double dt, const double* u, double* x) override {
    detail::require_call("discrete", plant, n_, dt);
    // A simulator plant's scratch memory, made on first use (and again for another plant).
    if (ws_plant_ != &plant) {
      ws_ = plant.make_workspace();
      ws_plant_ = &plant;
    }
    plant.discrete_step_with(ws_.get(), x, u, dt, next_.data());
    for (int i = 0; i < n_; ++i) x[i] = next_[i];
    ++stats_.steps;
    detail::require_finite("discrete", plant, t + dt, x, n_);
  }
  const IntegratorStats& stats() const override { return stats_; }
  std::string name() const override { return "discrete"; }

 private:
  int n_;
  std::vector<double> next_;  // discrete_step may not write x in place
  IntegratorStats stats_;
  std::unique_ptr<PlantWorkspace> ws_;  // scratch only: rewritten from x on every step
  const Plant* ws_plant_ = nullptr;
};

}  // namespace rlx
