#include "core/control/control_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace rlx {

const Schema<ControlMetricsConfig>& control_metrics_schema() {
  static const Schema<ControlMetricsConfig> s = [] {
    using C = ControlMetricsConfig;
    Schema<C> c("metrics");
    c.expression("error", &C::error,
                 "signed error whose step response is measured (default: env.error)");
    c.choice("band_kind", &C::band_kind,
             {{"relative", C::Band::relative}, {"absolute", C::Band::absolute}},
             "settling band relative to |e(t0)| or absolute, in the error's unit");
    c.number("band", &C::band, "", "settling band half-width", 0.0);
    c.number("steady_window", &C::steady_window, "",
             "fraction of the last samples whose mean error is the steady-state error", 0.0, 1.0);
    c.expression("goal", &C::goal, "non-zero inside the goal set (default: env.success_if)");
    return c;
  }();
  return s;
}

const std::vector<std::string>& ControlMetrics::names() {
  static const std::vector<std::string> n{
      "settling_time", "overshoot", "rise_time",  "steady_state_error", "iae",         "ise",
      "itae",          "effort",    "peak_input", "violation_time",     "time_to_goal"};
  return n;
}

std::vector<double> ControlMetrics::values() const {
  return {settling_time, overshoot, rise_time,  steady_state_error, iae,         ise,
          itae,          effort,    peak_input, violation_time,     time_to_goal};
}

namespace {

// The time between samples k and k+1 at which a linear interpolation of f crosses `level`
// (f[k] on one side, f[k+1] on the other).
double crossing(const std::vector<double>& t, double fk, double fk1, std::size_t k, double level) {
  const double d = fk1 - fk;
  if (d == 0.0) return t[k];
  return t[k] + (level - fk) / d * (t[k + 1] - t[k]);
}

// Integrals of the error over [t_0, t_N] by the trapezoidal rule.
void error_integrals(const ControlSignal& s, ControlMetrics& m) {
  m.iae = m.ise = m.itae = 0.0;
  for (std::size_t k = 0; k + 1 < s.t.size(); ++k) {
    const double h = s.t[k + 1] - s.t[k];
    const double a = std::abs(s.error[k]), b = std::abs(s.error[k + 1]);
    m.iae += 0.5 * h * (a + b);
    m.ise += 0.5 * h * (a * a + b * b);
    m.itae += 0.5 * h * ((s.t[k] - s.t[0]) * a + (s.t[k + 1] - s.t[0]) * b);
  }
}

// Settling: the last time |e| leaves the band, interpolated; t_0 when it never leaves it,
// undefined when the last sample is outside (not settled within the episode).
double settling_time(const ControlSignal& s, double band) {
  const auto& e = s.error;
  const std::size_t n = e.size();
  if (std::abs(e[n - 1]) > band) return kUndefined;
  for (std::size_t k = n - 1; k-- > 0;) {
    if (std::abs(e[k]) > band) {
      // The linearly interpolated e leaves the band through the edge on e[k]'s side.
      const double edge = e[k] > 0 ? band : -band;
      return crossing(s.t, e[k], e[k + 1], k, edge) - s.t[0];
    }
  }
  return 0.0;
}

// 10 % to 90 % rise of the progress p(t) = 1 - e(t) / e(t_0).
double rise_time(const ControlSignal& s) {
  const double e0 = s.error[0];
  double t10 = kUndefined;
  for (std::size_t k = 0; k + 1 < s.t.size(); ++k) {
    const double p = 1.0 - s.error[k] / e0, p1 = 1.0 - s.error[k + 1] / e0;
    if (std::isnan(t10) && p < 0.1 && p1 >= 0.1) t10 = crossing(s.t, p, p1, k, 0.1);
    if (p < 0.9 && p1 >= 0.9)
      return std::isnan(t10) ? kUndefined : crossing(s.t, p, p1, k, 0.9) - t10;
  }
  return kUndefined;
}

}  // namespace

ControlMetrics compute_control_metrics(const ControlSignal& s, const ControlMetricsConfig& cfg,
                                       bool has_error, bool has_limits, bool has_goal) {
  ControlMetrics m;
  const std::size_t intervals = s.effort.size();
  for (std::size_t k = 0; k < intervals; ++k) {
    const double h = s.t[k + 1] - s.t[k];
    m.effort += s.effort[k] * h;  // u is held over the interval: the integral is exact
    m.peak_input = std::max(m.peak_input, s.peak[k]);
  }
  if (has_limits) {
    m.violation_time = 0.0;
    for (std::size_t k = 0; k < intervals; ++k)
      if (s.outside_limits[k]) m.violation_time += s.t[k + 1] - s.t[k];
  }
  m.goal_measured = has_goal;
  if (has_goal)
    for (std::size_t k = 0; k < s.in_goal.size(); ++k)
      if (s.in_goal[k]) {
        m.time_to_goal = s.t[k] - s.t[0];
        break;
      }
  if (!has_error || s.error.empty()) return m;

  error_integrals(s, m);
  const std::size_t n = s.error.size();
  const auto window = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil(cfg.steady_window * static_cast<double>(n))));
  double sum = 0.0;
  for (std::size_t k = n - std::min(window, n); k < n; ++k) sum += s.error[k];
  m.steady_state_error = sum / static_cast<double>(std::min(window, n));

  const double e0 = s.error[0];
  const double band =
      cfg.band_kind == ControlMetricsConfig::Band::relative ? cfg.band * std::abs(e0) : cfg.band;
  // Without a step (e(t_0) = 0) overshoot and rise time are undefined, and so is a band
  // relative to |e(t_0)|.
  m.settling_measured = e0 != 0.0 || cfg.band_kind == ControlMetricsConfig::Band::absolute;
  if (m.settling_measured) m.settling_time = settling_time(s, band);
  if (e0 == 0.0) return m;
  double beyond = 0.0;  // how far e crosses zero to the other side of e(t_0)
  for (double e : s.error) beyond = std::max(beyond, -e * (e0 > 0 ? 1.0 : -1.0));
  m.overshoot = 100.0 * beyond / std::abs(e0);
  m.rise_time = rise_time(s);
  return m;
}

ControlMetricsSummary summarize_control_metrics(const std::vector<ControlMetrics>& episodes,
                                                const std::vector<double>& durations) {
  const auto& names = ControlMetrics::names();
  ControlMetricsSummary out;
  std::vector<double> sum(names.size(), 0.0);
  std::vector<int> counted(names.size(), 0);
  out.defined.assign(names.size(), 0);
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    const auto v = episodes[e].values();
    for (std::size_t i = 0; i < names.size(); ++i) {
      const bool to_goal = names[i] == "settling_time" || names[i] == "time_to_goal";
      if (!std::isnan(v[i])) {
        ++out.defined[i];
        sum[i] += v[i];
        ++counted[i];
      } else if (to_goal && (names[i] == "time_to_goal" ? episodes[e].goal_measured
                                                        : episodes[e].settling_measured)) {
        // Never settled (an error signal exists) or never in the goal set: the duration.
        sum[i] += durations[e];
        ++counted[i];
      }
    }
  }
  for (std::size_t i = 0; i < names.size(); ++i)
    out.mean.push_back(counted[i] ? sum[i] / counted[i] : kUndefined);
  return out;
}

}  // namespace rlx
