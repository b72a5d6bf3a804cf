// Control metrics against closed-form values of analytic signals (docs/evaluation.md):
// a first-order step response has known settling and rise times and error integrals, a
// second-order one a known overshoot; inputs held over each interval integrate exactly.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "core/control/control_metrics.hpp"

using namespace rlx;

namespace {

// Samples e(t) at t_k = k dt, k = 0..N, with a zero input.
ControlSignal sampled(const std::function<double(double)>& e, double dt, double duration) {
  ControlSignal s;
  const auto n = static_cast<long>(std::llround(duration / dt));
  for (long k = 0; k <= n; ++k) {
    s.t.push_back(static_cast<double>(k) * dt);
    s.error.push_back(e(static_cast<double>(k) * dt));
    if (k < n) {
      s.effort.push_back(0.0);
      s.peak.push_back(0.0);
      s.outside_limits.push_back(0);
    }
  }
  return s;
}

ControlMetrics of(const ControlSignal& s, ControlMetricsConfig cfg = {}) {
  return compute_control_metrics(s, cfg, true, false, false);
}

}  // namespace

TEST_CASE("first-order step response: settling, rise time and error integrals") {
  const double tau = 0.5, e0 = 2.0, T = 5.0;
  const auto s = sampled([&](double t) { return e0 * std::exp(-t / tau); }, 1e-3, T);
  const ControlMetrics m = of(s);
  // |e| = 2 % of |e0| at t = tau ln 50; 10 % to 90 % of the step from tau ln(10/9) to tau ln 10.
  CHECK(m.settling_time == Approx(tau * std::log(50.0)).epsilon(1e-6));
  CHECK(m.rise_time == Approx(tau * std::log(9.0)).epsilon(1e-6));
  CHECK(m.overshoot == 0.0);
  const double decay = std::exp(-T / tau);
  CHECK(m.iae == Approx(e0 * tau * (1 - decay)).epsilon(1e-6));
  // The trapezoidal rule errs by about h^2 / (12 tau_e^2) relative: 1.3e-6 for e^2 (tau_e = tau /
  // 2).
  CHECK(m.ise == Approx(e0 * e0 * tau / 2 * (1 - decay * decay)).epsilon(3e-6));
  CHECK(m.itae == Approx(e0 * tau * tau * (1 - decay * (1 + T / tau))).epsilon(1e-6));
  CHECK(m.effort == 0.0);
  CHECK(std::isnan(m.violation_time));  // no limits set
  CHECK(std::isnan(m.time_to_goal));    // no goal set
  CHECK(m.settling_measured);
  CHECK_FALSE(m.goal_measured);

  SECTION("an absolute band") {
    ControlMetricsConfig cfg;
    cfg.band_kind = ControlMetricsConfig::Band::absolute;
    cfg.band = 0.1;  // |e| = 0.1 at t = tau ln(e0 / 0.1)
    CHECK(of(s, cfg).settling_time == Approx(tau * std::log(e0 / 0.1)).epsilon(1e-6));
  }
  SECTION("a negative step gives the same times") {
    const auto neg = sampled([&](double t) { return -e0 * std::exp(-t / tau); }, 1e-3, T);
    CHECK(of(neg).settling_time == Approx(m.settling_time));
    CHECK(of(neg).rise_time == Approx(m.rise_time));
    CHECK(of(neg).iae == Approx(m.iae));
  }
}

TEST_CASE("second-order step response: overshoot exp(-pi zeta / sqrt(1 - zeta^2))") {
  const double zeta = 0.5, wn = 4.0, wd = wn * std::sqrt(1 - zeta * zeta);
  // y = 1 - exp(-zeta wn t) (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t); e = y - 1.
  auto e = [&](double t) {
    return -std::exp(-zeta * wn * t) *
           (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  };
  const ControlMetrics m = of(sampled(e, 1e-4, 6.0));
  CHECK(m.overshoot ==
        Approx(100 * std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta))).epsilon(1e-6));
  // |e| <= exp(-zeta wn t) / sqrt(1 - zeta^2): the 2 % band is last left after the first
  // peak at pi / wd and before the envelope enters it.
  CHECK(m.settling_time > M_PI / wd);
  CHECK(m.settling_time < -std::log(0.02 * std::sqrt(1 - zeta * zeta)) / (zeta * wn));
  CHECK(std::abs(e(m.settling_time)) == Approx(0.02).epsilon(1e-3));
}

TEST_CASE("steady-state error is the mean over the final window") {
  // e = 0.3 for the first half, 0.1 after: the last 10 % of samples average 0.1.
  const auto s = sampled([](double t) { return t < 1.0 ? 0.3 : 0.1; }, 0.01, 2.0);
  const ControlMetrics m = of(s);
  CHECK(m.steady_state_error == Approx(0.1));
  CHECK(std::isnan(m.settling_time));  // 0.1 stays outside 2 % of 0.3: never settled
  ControlMetricsConfig cfg;
  cfg.steady_window = 1.0;  // every sample: t_k = k / 100, 100 samples of 0.3 and 101 of 0.1
  CHECK(of(s, cfg).steady_state_error == Approx((100 * 0.3 + 101 * 0.1) / 201));
}

TEST_CASE("inputs held over each interval: effort and peak are exact sums") {
  ControlSignal s;
  s.t = {0.0, 0.1, 0.3, 0.6};  // uneven intervals 0.1, 0.2, 0.3
  s.effort = {4.0, 1.0, 9.0};  // sum_i u_i^2 on each interval
  s.peak = {2.0, 1.0, 3.0};
  s.outside_limits = {0, 1, 1};
  s.in_goal = {0, 0, 1, 1};
  const ControlMetrics m = compute_control_metrics(s, {}, false, true, true);
  CHECK(m.effort == Approx(4.0 * 0.1 + 1.0 * 0.2 + 9.0 * 0.3));
  CHECK(m.peak_input == 3.0);
  CHECK(m.violation_time == Approx(0.5));
  CHECK(m.time_to_goal == Approx(0.3));
  CHECK(std::isnan(m.iae));  // no error signal: error metrics undefined
  CHECK(std::isnan(m.settling_time));
  CHECK_FALSE(m.settling_measured);
}

TEST_CASE("no step: e(t0) = 0 leaves overshoot, rise and relative settling undefined") {
  const auto s = sampled([](double) { return 0.0; }, 0.1, 1.0);
  const ControlMetrics m = of(s);
  CHECK(std::isnan(m.overshoot));
  CHECK(std::isnan(m.rise_time));
  CHECK(std::isnan(m.settling_time));
  CHECK_FALSE(m.settling_measured);
  CHECK(m.iae == 0.0);
  ControlMetricsConfig cfg;
  cfg.band_kind = ControlMetricsConfig::Band::absolute;
  CHECK(of(s, cfg).settling_time == 0.0);  // inside an absolute band from the start
}

TEST_CASE("summary: never settled counts as the episode's duration, undefined is left out") {
  ControlMetrics settled, unsettled, none;
  settled.settling_time = 1.0;
  settled.settling_measured = unsettled.settling_measured = true;
  settled.overshoot = 10.0;
  unsettled.overshoot = 30.0;
  const auto sum = summarize_control_metrics({settled, unsettled, none}, {5.0, 4.0, 3.0});
  const auto& names = ControlMetrics::names();
  const auto at = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  CHECK(sum.mean[at("settling_time")] == Approx((1.0 + 4.0) / 2));  // `none` measured nothing
  CHECK(sum.defined[at("settling_time")] == 1);
  CHECK(sum.mean[at("overshoot")] == Approx(20.0));
  CHECK(std::isnan(sum.mean[at("time_to_goal")]));
}
