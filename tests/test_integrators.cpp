// Integrators checked against exact solutions (harmonic oscillator, linear decay under a
// zero-order-held input, x' = cos t), a tight reference run (pendulum), their convergence
// order, and their failure modes (finite-time blow-up, discrete/continuous mismatch).
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/sim/integrator.hpp"
#include "core/sim/plant.hpp"

namespace {

using Catch::Matchers::Contains;
using rlx::IntegrationError;
using rlx::Integrator;
using rlx::IntegratorConfig;
using rlx::OptionValues;
using rlx::Plant;
using rlx::PlantInfo;

PlantInfo make_info(const std::string& name, const std::vector<std::string>& states, int n_inputs,
                    const std::string& default_integrator = "rk4", bool discrete = false) {
  PlantInfo info;
  info.name = name;
  for (const auto& s : states) info.states.push_back({s, "", "", -rlx::kInf, rlx::kInf});
  for (int i = 0; i < n_inputs; ++i)
    info.inputs.push_back({i == 0 ? "u" : "u" + std::to_string(i), "", "", -rlx::kInf, rlx::kInf});
  info.default_integrator = default_integrator;
  info.discrete = discrete;
  return info;
}

// x'' = -w^2 x; exact x(t) = x0 cos(w t) + v0/w sin(w t).
class Oscillator : public Plant {
 public:
  explicit Oscillator(double w) : w_(w), info_(make_info("oscillator", {"x", "v"}, 0)) {}
  const PlantInfo& info() const override { return info_; }
  void rhs(double, const double* x, const double*, double* dxdt) const override {
    dxdt[0] = x[1];
    dxdt[1] = -w_ * w_ * x[0];
  }
  OptionValues param_values() const override { return {}; }
  void exact(double t, double x0, double v0, double* out) const {
    out[0] = x0 * std::cos(w_ * t) + v0 / w_ * std::sin(w_ * t);
    out[1] = -x0 * w_ * std::sin(w_ * t) + v0 * std::cos(w_ * t);
  }

 private:
  double w_;
  PlantInfo info_;
};

// dx/dt = -k x + u; exact under ZOH: x+ = e^{-k dt} x + (1 - e^{-k dt}) u / k.
class Decay : public Plant {
 public:
  explicit Decay(double k) : k_(k), info_(make_info("decay", {"x"}, 1)) {}
  const PlantInfo& info() const override { return info_; }
  void rhs(double, const double* x, const double* u, double* dxdt) const override {
    dxdt[0] = -k_ * x[0] + u[0];
  }
  OptionValues param_values() const override { return {}; }
  double k() const { return k_; }

 private:
  double k_;
  PlantInfo info_;
};

// dx/dt = cos t: exact x = sin t. Fails if an integrator passes the wrong stage times.
class Clock : public Plant {
 public:
  Clock() : info_(make_info("clock", {"x"}, 0)) {}
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double*, const double*, double* dxdt) const override {
    dxdt[0] = std::cos(t);
  }
  OptionValues param_values() const override { return {}; }

 private:
  PlantInfo info_;
};

// Undamped pendulum theta'' = -(g/l) sin theta; energy E = omega^2/2 - (g/l) cos theta.
class Pendulum : public Plant {
 public:
  Pendulum() : info_(make_info("pendulum", {"theta", "omega"}, 0)) {}
  const PlantInfo& info() const override { return info_; }
  void rhs(double, const double* x, const double*, double* dxdt) const override {
    dxdt[0] = x[1];
    dxdt[1] = -kGl * std::sin(x[0]);
  }
  OptionValues param_values() const override { return {}; }
  static double energy(const double* x) { return 0.5 * x[1] * x[1] - kGl * std::cos(x[0]); }
  static constexpr double kGl = 9.81 / 0.5;

 private:
  PlantInfo info_;
};

// dx/dt = x^2 from x(0) = 1: x = 1/(1 - t) blows up at t = 1.
class BlowUp : public Plant {
 public:
  BlowUp() : info_(make_info("blowup", {"x"}, 0, "dp45")) {}
  const PlantInfo& info() const override { return info_; }
  void rhs(double, const double* x, const double*, double* dxdt) const override {
    dxdt[0] = x[0] * x[0];
  }
  OptionValues param_values() const override { return {}; }

 private:
  PlantInfo info_;
};

// Stiff: x' = -lambda (x - cos t) - sin t, exact x = cos t from x(0) = 1.
class Stiff : public Plant {
 public:
  explicit Stiff(double lambda) : lambda_(lambda), info_(make_info("stiff", {"x"}, 0, "cvode")) {}
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double*, double* dxdt) const override {
    dxdt[0] = -lambda_ * (x[0] - std::cos(t)) - std::sin(t);
  }
  OptionValues param_values() const override { return {}; }

 private:
  double lambda_;
  PlantInfo info_;
};

// A discrete-time plant: x+ = a x + dt u.
class LinearMap : public Plant {
 public:
  LinearMap() : info_(make_info("linear_map", {"x"}, 1, "discrete", true)) {}
  const PlantInfo& info() const override { return info_; }
  void rhs(double, const double*, const double*, double* dxdt) const override { dxdt[0] = 0; }
  void discrete_step(const double* x, const double* u, double dt, double* x_next) const override {
    x_next[0] = 0.9 * x[0] + dt * u[0];
  }
  OptionValues param_values() const override { return {}; }

 private:
  PlantInfo info_;
};

// A plant whose rhs throws, to check that exceptions cross CVODE's C frames intact.
class Throwing : public Plant {
 public:
  Throwing() : info_(make_info("throwing", {"x"}, 0)) {}
  const PlantInfo& info() const override { return info_; }
  void rhs(double, const double*, const double*, double*) const override {
    throw std::domain_error("rhs refused");
  }
  OptionValues param_values() const override { return {}; }

 private:
  PlantInfo info_;
};

std::unique_ptr<Integrator> make(const Plant& plant, const std::string& method, int substeps = 0,
                                 double rtol = 1e-6, double atol = 1e-9) {
  IntegratorConfig cfg;
  cfg.method = method;
  cfg.substeps = substeps;
  cfg.rtol = rtol;
  cfg.atol = atol;
  return rlx::make_integrator(cfg, plant.info());
}

// Max-norm error of the oscillator (w = 2, x0 = 1, v0 = 0) after `periods` of dt.
double oscillator_error(Integrator& integ, int periods, double dt) {
  const Oscillator osc(2.0);
  double x[2] = {1.0, 0.0};
  for (int k = 0; k < periods; ++k) integ.advance(osc, k * dt, dt, nullptr, x);
  double ref[2];
  osc.exact(periods * dt, 1.0, 0.0, ref);
  return std::max(std::abs(x[0] - ref[0]), std::abs(x[1] - ref[1]) / 2.0);
}

const std::vector<std::string> kContinuous = {"cvode", "cvode_adams", "dp45", "euler", "rk4"};

}  // namespace

TEST_CASE("integrator registry is sorted and lists every method", "[integrators][unit]") {
  const auto& reg = rlx::integrator_registry();
  std::vector<std::string> names;
  for (const auto& e : reg) {
    names.push_back(e.name);
    CHECK_FALSE(e.summary.empty());
    CHECK_FALSE(e.options.empty());
  }
  CHECK(names ==
        std::vector<std::string>{"cvode", "cvode_adams", "discrete", "dp45", "euler", "rk4"});
  CHECK(std::is_sorted(names.begin(), names.end()));
}

TEST_CASE("make_integrator builds every method under its own name", "[integrators][unit]") {
  const Oscillator osc(1.0);
  for (const auto& m : kContinuous) CHECK(make(osc, m)->name() == m);
  CHECK(make(LinearMap(), "discrete")->name() == "discrete");
}

TEST_CASE("empty method and zero substeps mean the plant's defaults", "[integrators][unit]") {
  Clock clock;
  PlantInfo info = clock.info();
  info.default_integrator = "euler";
  info.default_substeps = 3;
  auto integ = rlx::make_integrator(IntegratorConfig{}, info);
  CHECK(integ->name() == "euler");
  double x = 0.0;
  integ->advance(clock, 0.0, 0.03, nullptr, &x);
  CHECK(integ->stats().rhs_evals == 3);
  CHECK(integ->stats().steps == 3);

  IntegratorConfig cfg;
  cfg.substeps = 5;
  auto integ5 = rlx::make_integrator(cfg, info);
  integ5->advance(clock, 0.0, 0.03, nullptr, &x);
  CHECK(integ5->stats().rhs_evals == 5);

  PlantInfo no_default = clock.info();
  no_default.default_integrator = "";
  CHECK_THROWS_AS(rlx::make_integrator(IntegratorConfig{}, no_default), std::invalid_argument);
}

TEST_CASE("unknown method names the nearest valid one and lists all", "[integrators][unit]") {
  const Oscillator osc(1.0);
  CHECK_THROWS_AS(make(osc, "rk5"), std::invalid_argument);
  CHECK_THROWS_WITH(make(osc, "rk5"),
                    Contains("'rk5'") && Contains("did you mean 'rk4'") &&
                        Contains("cvode, cvode_adams, discrete, dp45, euler, rk4"));
  CHECK_THROWS_WITH(make(osc, "cvode_adam"), Contains("did you mean 'cvode_adams'"));
}

TEST_CASE("discrete and continuous plants reject the other kind of method", "[integrators][unit]") {
  const LinearMap map;
  const Oscillator osc(1.0);
  for (const auto& m : kContinuous) {
    CHECK_THROWS_AS(make(map, m), std::invalid_argument);
    CHECK_THROWS_WITH(make(map, m), Contains("discrete") && Contains("linear_map"));
  }
  CHECK_THROWS_AS(make(osc, "discrete"), std::invalid_argument);
  CHECK_THROWS_WITH(make(osc, "discrete"), Contains("oscillator") && Contains("ODE"));
}

TEST_CASE("invalid integrator settings are rejected", "[integrators][unit]") {
  const Oscillator osc(1.0);
  CHECK_THROWS_AS(make(osc, "rk4", -1), std::invalid_argument);
  CHECK_THROWS_AS(make(osc, "dp45", 0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(make(osc, "cvode", 0, 1e-6, -1.0), std::invalid_argument);
  IntegratorConfig cfg;
  cfg.method = "dp45";
  cfg.max_step = -0.1;
  CHECK_THROWS_AS(rlx::make_integrator(cfg, osc.info()), std::invalid_argument);
}

TEST_CASE("discrete integrator applies the plant's map once per period", "[integrators][unit]") {
  const LinearMap map;
  auto integ = make(map, "");
  double x = 1.0, ref = 1.0;
  for (int k = 0; k < 10; ++k) {
    const double u = 0.5 * k;
    integ->advance(map, k * 0.1, 0.1, &u, &x);
    ref = 0.9 * ref + 0.1 * u;
  }
  CHECK(x == Approx(ref).epsilon(1e-15));
  CHECK(integ->stats().steps == 10);
}

TEST_CASE("euler converges at order 1", "[integrators][physics]") {
  // One oscillator period 2 pi / w = pi s, dt = 0.05 (63 periods).
  const double e10 = oscillator_error(*make(Oscillator(2.0), "euler", 10), 63, 0.05);
  const double e20 = oscillator_error(*make(Oscillator(2.0), "euler", 20), 63, 0.05);
  INFO("euler errors " << e10 << " " << e20);
  CHECK(e10 < 0.05);
  CHECK(e10 / e20 == Approx(2.0).margin(0.2));
}

TEST_CASE("rk4 converges at order 4", "[integrators][physics]") {
  const double e1 = oscillator_error(*make(Oscillator(2.0), "rk4", 1), 63, 0.05);
  const double e2 = oscillator_error(*make(Oscillator(2.0), "rk4", 2), 63, 0.05);
  const double e4 = oscillator_error(*make(Oscillator(2.0), "rk4", 4), 63, 0.05);
  INFO("rk4 errors " << e1 << " " << e2 << " " << e4);
  CHECK(e1 < 1e-4);
  CHECK(e1 / e2 == Approx(16.0).margin(2.0));
  CHECK(e2 / e4 == Approx(16.0).margin(2.0));
}

TEST_CASE("dp45 meets its tolerance on the oscillator", "[integrators][physics]") {
  // Amplitude 1, so relative error = absolute error. In 20 ms periods (10 s) the period
  // caps the step and the error is far below rtol; in 0.5 s periods the steps adapt, and
  // the error follows rtol.
  const double e8 = oscillator_error(*make(Oscillator(2.0), "dp45", 0, 1e-8, 1e-10), 500, 0.02);
  CHECK(e8 < 1e-6);
  const double l6 = oscillator_error(*make(Oscillator(2.0), "dp45", 0, 1e-6, 1e-9), 20, 0.5);
  const double l8 = oscillator_error(*make(Oscillator(2.0), "dp45", 0, 1e-8, 1e-11), 20, 0.5);
  const double l10 = oscillator_error(*make(Oscillator(2.0), "dp45", 0, 1e-10, 1e-13), 20, 0.5);
  INFO("dp45 errors: dt 0.02 rtol 1e-8 " << e8 << "; dt 0.5 rtol 1e-6, 1e-8, 1e-10 " << l6 << " "
                                         << l8 << " " << l10);
  CHECK(l8 < 1e-6);
  CHECK(l8 < l6 / 5);
  CHECK(l10 < l8 / 5);
}

TEST_CASE("dp45 takes large steps when dt is long and counts its work", "[integrators][unit]") {
  const Oscillator osc(2.0);
  auto integ = make(osc, "dp45", 0, 1e-8, 1e-10);
  double x[2] = {1.0, 0.0};
  integ->advance(osc, 0.0, 10.0, nullptr, x);  // one long period: steps adapt freely
  double ref[2];
  osc.exact(10.0, 1.0, 0.0, ref);
  CHECK(std::abs(x[0] - ref[0]) < 1e-6);
  const auto& s = integ->stats();
  CHECK(s.steps > 20);
  CHECK(s.steps < 2000);
  // k1 at the period start, one HINIT evaluation, six stages per attempted step (FSAL).
  CHECK(s.rhs_evals == 2 + 6 * (s.steps + s.rejected_steps));
}

TEST_CASE("cvode and cvode_adams meet their tolerance on the oscillator",
          "[integrators][physics]") {
  for (const std::string m : {"cvode", "cvode_adams"}) {
    auto integ = make(Oscillator(2.0), m, 0, 1e-8, 1e-10);
    const double e = oscillator_error(*integ, 500, 0.02);
    INFO(m << " error " << e);
    CHECK(e < 1e-5);
    CHECK(integ->stats().steps >= 500);
    CHECK(integ->stats().rhs_evals > integ->stats().steps);
  }
}

namespace {
// A continuous method, its substeps and the error it must stay under.
struct MethodCase {
  std::string method;
  int substeps;
  double tol;
};
}  // namespace

TEST_CASE("every continuous method holds u over the period (ZOH exact solution)",
          "[integrators][physics]") {
  const Decay plant(2.0);
  const double dt = 0.1;
  for (const auto& c :
       {MethodCase{"euler", 100, 2e-3}, MethodCase{"rk4", 4, 1e-7}, MethodCase{"dp45", 0, 1e-7},
        MethodCase{"cvode", 0, 1e-6}, MethodCase{"cvode_adams", 0, 1e-6}}) {
    auto integ = make(plant, c.method, c.substeps, 1e-9, 1e-12);
    double x = 0.5, ref = 0.5, worst = 0.0;
    const double decay = std::exp(-plant.k() * dt);
    for (int k = 0; k < 50; ++k) {
      const double u = 3.0 * std::sin(0.7 * k) + (k % 5 == 0 ? 2.0 : 0.0);  // jumps every period
      integ->advance(plant, k * dt, dt, &u, &x);
      ref = decay * ref + (1.0 - decay) * u / plant.k();
      worst = std::max(worst, std::abs(x - ref));
    }
    INFO(c.method << " worst ZOH error " << worst);
    CHECK(worst < c.tol);
  }
}

TEST_CASE("every continuous method passes the right times to rhs", "[integrators][physics]") {
  const Clock clock;
  const double t0 = 1.0, dt = 0.02;
  for (const auto& c :
       {MethodCase{"euler", 10, 2e-3}, MethodCase{"rk4", 1, 1e-9}, MethodCase{"dp45", 0, 1e-7},
        MethodCase{"cvode", 0, 1e-6}, MethodCase{"cvode_adams", 0, 1e-6}}) {
    auto integ = make(clock, c.method, c.substeps, 1e-9, 1e-12);
    double x = std::sin(t0);
    for (int k = 0; k < 100; ++k) integ->advance(clock, t0 + k * dt, dt, nullptr, &x);
    INFO(c.method << " clock error " << std::abs(x - std::sin(t0 + 100 * dt)));
    CHECK(std::abs(x - std::sin(t0 + 100 * dt)) < c.tol);
  }
}

TEST_CASE("nonlinear pendulum agrees with a tight dp45 reference", "[integrators][physics]") {
  const Pendulum pend;
  const double dt = 0.02;
  const int periods = 250;  // 5 s, large swing from 2.5 rad
  auto run = [&](Integrator& integ, std::vector<double>& traj) {
    double x[2] = {2.5, 0.0};
    for (int k = 0; k < periods; ++k) {
      integ.advance(pend, k * dt, dt, nullptr, x);
      traj.push_back(x[0]);
      traj.push_back(x[1]);
    }
    return Pendulum::energy(x);
  };
  std::vector<double> ref;
  const double x0[2] = {2.5, 0.0};
  const double e_end = run(*make(pend, "dp45", 0, 1e-12, 1e-14), ref);
  CHECK(std::abs(e_end - Pendulum::energy(x0)) < 1e-9);  // the reference conserves energy

  auto deviation = [&](const std::string& method, int substeps, double rtol) {
    std::vector<double> traj;
    run(*make(pend, method, substeps, rtol, rtol * 1e-2), traj);
    double worst = 0.0;
    for (std::size_t i = 0; i < ref.size(); ++i)
      worst = std::max(worst, std::abs(traj[i] - ref[i]));
    return worst;
  };
  // CVODE restarts at order 1 every period (u jumps), and its global error over 250 restarts
  // is far above rtol: measured ~8e-5 at rtol 1e-8, ~2e-6 at 1e-10 (dp45: 7e-8 at 1e-8).
  struct Case {
    std::string method;
    int substeps;
    double rtol;
    double tol;
  };
  for (const auto& c : {Case{"rk4", 10, 1e-6, 1e-6}, Case{"dp45", 0, 1e-8, 1e-6},
                        Case{"cvode", 0, 1e-10, 1e-5}, Case{"cvode_adams", 0, 1e-10, 1e-5}}) {
    const double worst = deviation(c.method, c.substeps, c.rtol);
    INFO(c.method << " worst deviation from reference " << worst);
    CHECK(worst < c.tol);
  }
  for (const std::string m : {"dp45", "cvode", "cvode_adams"}) {
    const double e6 = deviation(m, 0, 1e-6), e8 = deviation(m, 0, 1e-8);
    const double e10 = deviation(m, 0, 1e-10);
    INFO(m << " deviation at rtol 1e-6, 1e-8, 1e-10: " << e6 << " " << e8 << " " << e10);
    CHECK(e8 < e6);
    CHECK(e10 < e8);
    CHECK(e6 < 1e-1);
  }
}

TEST_CASE("cvode handles a stiff plant that dp45 must crawl through", "[integrators][physics]") {
  const Stiff plant(1e5);
  long steps[2] = {0, 0};
  int i = 0;
  for (const std::string m : {"cvode", "dp45"}) {
    auto integ = make(plant, m, 0, 1e-8, 1e-10);
    double x = 1.0;
    for (int k = 0; k < 50; ++k) integ->advance(plant, k * 0.02, 0.02, nullptr, &x);
    INFO(m << " stiff error " << std::abs(x - std::cos(1.0)) << " steps " << integ->stats().steps);
    CHECK(std::abs(x - std::cos(1.0)) < 1e-6);
    steps[i++] = integ->stats().steps;
  }
  // dp45's stability limit (h < 3.3 / lambda) forces ~600 steps per period.
  CHECK(steps[0] * 10 < steps[1]);
}

TEST_CASE("reset() makes a rerun bit-identical to a fresh integrator", "[integrators][unit]") {
  const Pendulum pend;
  for (const auto& m : kContinuous) {
    auto run = [&](Integrator& integ) {
      std::vector<double> out;
      double x[2] = {1.0, 0.5};
      for (int k = 0; k < 100; ++k) {
        integ.advance(pend, k * 0.02, 0.02, nullptr, x);
        out.push_back(x[0]);
        out.push_back(x[1]);
      }
      return out;
    };
    auto reused = make(pend, m, 2);
    const auto first = run(*reused);
    reused->reset();
    const auto second = run(*reused);
    const auto fresh = run(*make(pend, m, 2));
    INFO(m);
    CHECK(first == second);
    CHECK(first == fresh);
  }
}

TEST_CASE("a solution that blows up is an IntegrationError, not a crash",
          "[integrators][physics]") {
  const BlowUp plant;
  for (const std::string m : {"dp45", "cvode", "cvode_adams"}) {
    INFO(m);
    // In control periods: x = 1/(1 - t) has a singularity at t = 1, inside the 2 s.
    auto integ = make(plant, m);
    double x = 1.0;
    int k = 0;
    try {
      for (; k < 100; ++k) integ->advance(plant, k * 0.02, 0.02, nullptr, &x);
      FAIL("no IntegrationError over 2 s");
    } catch (const IntegrationError& e) {
      INFO(e.what());
      CHECK(k >= 48);  // t < 0.96: x < 25 is still well resolved
      CHECK(k <= 50);
      CHECK_THAT(e.what(), Contains(m == "dp45" ? "dp45" : "CVode"));
    }
    // In one call over 2 s.
    auto once = make(plant, m);
    double y = 1.0;
    CHECK_THROWS_AS(once->advance(plant, 0.0, 2.0, nullptr, &y), IntegrationError);
  }
}

TEST_CASE("cvode reports its failing call and flag", "[integrators][unit]") {
  const BlowUp plant;
  auto integ = make(plant, "cvode");
  double x = 1.0;
  CHECK_THROWS_WITH(integ->advance(plant, 0.0, 2.0, nullptr, &x),
                    Contains("CVode failed: CV_") && Contains("(flag -") && Contains("at t="));
}

TEST_CASE("an exception from rhs passes through cvode unchanged", "[integrators][unit]") {
  const Throwing plant;
  for (const std::string m : {"cvode", "cvode_adams"}) {
    auto integ = make(plant, m);
    double x = 0.0;
    CHECK_THROWS_AS(integ->advance(plant, 0.0, 0.02, nullptr, &x), std::domain_error);
  }
}

TEST_CASE("a non-positive period or a foreign plant is refused", "[integrators][unit]") {
  const Clock clock;
  const Oscillator osc(1.0);
  for (const auto& m : kContinuous) {
    auto integ = make(clock, m);
    double x[2] = {0.0, 0.0};
    INFO(m);
    CHECK_THROWS_AS(integ->advance(clock, 0.0, 0.0, nullptr, x), std::invalid_argument);
    CHECK_THROWS_AS(integ->advance(osc, 0.0, 0.02, nullptr, x), std::logic_error);
  }
}

TEST_CASE("a non-finite state is an IntegrationError for every method", "[integrators][unit]") {
  const Clock clock;
  for (const auto& m : kContinuous) {
    auto integ = make(clock, m);
    double x = std::nan("");
    INFO(m);
    CHECK_THROWS_AS(integ->advance(clock, 0.0, 0.02, nullptr, &x), IntegrationError);
  }
}
