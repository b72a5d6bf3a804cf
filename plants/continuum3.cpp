#include "plants/continuum3.hpp"

#include <cmath>

namespace rlx {

namespace continuum {
namespace {

// sin(z)/z and its derivative, with series near 0 (the arc becomes a straight line).
double sinc(double z) { return std::abs(z) < 1e-4 ? 1.0 - z * z / 6.0 : std::sin(z) / z; }
double sinc_prime(double z) {
  return std::abs(z) < 1e-4 ? -z / 3.0 + z * z * z / 30.0
                            : (z * std::cos(z) - std::sin(z)) / (z * z);
}

// Unit tangent at heading alpha (measured from +y, counter-clockwise positive).
Eigen::Vector2d tangent(double alpha) { return {-std::sin(alpha), std::cos(alpha)}; }
Eigen::Vector2d rot90(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

}  // namespace

// A section of curvature k starting at heading A0 ends at heading A0 + k L; its chord has
// length L sinc(k L / 2) and points along the mean heading A0 + k L / 2.
Eigen::Vector2d forward_kinematics(const Eigen::Vector3d& kappa, double length) {
  Eigen::Vector2d tip = Eigen::Vector2d::Zero();
  double heading = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double half = 0.5 * kappa[i] * length;
    tip += length * sinc(half) * tangent(heading + half);
    heading += 2.0 * half;
  }
  return tip;
}

// Column j: d(chord_j)/d(kappa_j), plus the sections after j rotating rigidly about the end
// of section j by d(heading) = L d(kappa_j): L * rot90(chord_i) for i > j.
Jacobian analytic_jacobian(const Eigen::Vector3d& kappa, double length) {
  Eigen::Vector2d chord[3];
  double start[3];
  double heading = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double half = 0.5 * kappa[i] * length;
    start[i] = heading;
    chord[i] = length * sinc(half) * tangent(heading + half);
    heading += 2.0 * half;
  }
  Jacobian jac;
  for (int j = 0; j < 3; ++j) {
    const double half = 0.5 * kappa[j] * length;
    const Eigen::Vector2d t = tangent(start[j] + half);
    Eigen::Vector2d col = length * 0.5 * length * (sinc_prime(half) * t + sinc(half) * rot90(t));
    for (int i = j + 1; i < 3; ++i) col += length * rot90(chord[i]);
    jac.col(j) = col;
  }
  return jac;
}

Jacobian numerical_jacobian(const Eigen::Vector3d& kappa, double length, double h) {
  Jacobian jac;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d plus = kappa, minus = kappa;
    plus[j] += h;
    minus[j] -= h;
    jac.col(j) = (forward_kinematics(plus, length) - forward_kinematics(minus, length)) / (2 * h);
  }
  return jac;
}

}  // namespace continuum

const Schema<Continuum3Params>& Continuum3::schema() {
  using P = Continuum3Params;
  static const Schema<P> s =
      Schema<P>("plant continuum3")
          .number("length", &P::length, "m", "length of each section", 1e-6, 1e2)
          .number("kappa_min", &P::kappa_min, "1/m", "lower curvature bound", -1e4, 1e4)
          .number("kappa_max", &P::kappa_max, "1/m", "upper curvature bound", -1e4, 1e4)
          .number("rate_max", &P::rate_max, "1/(m s)", "curvature-rate limit (input bound)", 1e-9,
                  1e4)
          .number("fd_step", &P::fd_step, "1/m", "central-difference step for the Jacobian", 1e-12,
                  1e-1);
  return s;
}

const PlantInfo& Continuum3::static_info() {
  static const PlantInfo info = [] {
    PlantInfo i;
    i.name = "continuum3";
    i.summary = "three-section planar continuum robot, curvature-rate inputs (seed 003)";
    i.equation = "003 eqs. (3)-(4), Table 1: x' = J(kappa) kappa', Euler step dt = 0.05 s";
    i.assumptions =
        "Kinematic model only (the paper's; no mechanics). Three constant-curvature sections "
        "of equal length; base at (0, 0) pointing along +y; positive curvature bends "
        "counter-clockwise, towards -x (the only one of the four conventions that reaches the "
        "paper's goal (-0.2, 0.15): kappa = (4.8, 9.0, 4.6) puts the tip 0.13 mm from it). "
        "kappa_i' = dkappa_i (clipped to +-rate_max), except 0 when kappa_i is at or beyond a "
        "bound and the rate pushes outward; with Euler a step can overshoot a bound by at most "
        "rate_max dt (0.05 1/m with the defaults). The tip (x, y) is a state integrated with "
        "J evaluated by central differences (step fd_step) as in the paper, so under euler "
        "it drifts from fk(kappa) by O(dt) per step (the paper's model); complete_state() "
        "sets it to fk(kappa) at reset. With the defaults the task space is x in [-0.25, "
        "-0.057] m, y in [-0.10, 0.233] m.";
    i.states = {
        {"kappa1", "1/m", "curvature of section 1 (base)", 4.0, 16.0},
        {"kappa2", "1/m", "curvature of section 2", 4.0, 16.0},
        {"kappa3", "1/m", "curvature of section 3 (tip)", 4.0, 16.0},
        {"x", "m", "tip x (integrated, see assumptions)", -kInf, kInf},
        {"y", "m", "tip y (integrated, see assumptions)", -kInf, kInf},
    };
    i.inputs = {
        {"dkappa1", "1/(m s)", "curvature rate of section 1", -1.0, 1.0},
        {"dkappa2", "1/(m s)", "curvature rate of section 2", -1.0, 1.0},
        {"dkappa3", "1/(m s)", "curvature rate of section 3", -1.0, 1.0},
    };
    i.params = schema().describe();
    i.default_integrator = "euler";  // the paper's eq. (4): x_{t+1} = x_t + J q' dt
    i.default_substeps = 1;
    i.default_dt = 0.05;
    return i;
  }();
  return info;
}

std::unique_ptr<Plant> Continuum3::make(const OptionValues& values) {
  return std::make_unique<Continuum3>(schema().read(values, "plant.params"));
}

Continuum3::Continuum3(const Continuum3Params& p) : p_(p), info_(static_info()) {
  length_ = p.length;
  kappa_min_ = p.kappa_min;
  kappa_max_ = p.kappa_max;
  rate_max_ = p.rate_max;
  h_ = p.fd_step;
  if (!(kappa_min_ < kappa_max_))
    throw ConfigError(
        "plant.params.kappa_max",
        "plant continuum3: kappa_max must be > kappa_min (" + format_number(kappa_min_) + ")");
  for (int i = 0; i < 3; ++i) {
    info_.states[i].lo = kappa_min_;
    info_.states[i].hi = kappa_max_;
    info_.inputs[i].lo = -rate_max_;
    info_.inputs[i].hi = rate_max_;
  }
}

void Continuum3::rhs(double, const double* x, const double* u, double* dxdt) const {
  Eigen::Vector3d rate;
  for (int i = 0; i < 3; ++i) {
    double r = clip(u[i], -rate_max_, rate_max_);
    if ((x[i] >= kappa_max_ && r > 0.0) || (x[i] <= kappa_min_ && r < 0.0)) r = 0.0;
    rate[i] = r;
    dxdt[i] = r;
  }
  const Eigen::Vector3d kappa(x[0], x[1], x[2]);
  const Eigen::Vector2d tip_rate = continuum::numerical_jacobian(kappa, length_, h_) * rate;
  dxdt[3] = tip_rate.x();
  dxdt[4] = tip_rate.y();
}

void Continuum3::complete_state(double* x) const {
  const Eigen::Vector2d tip = continuum::forward_kinematics({x[0], x[1], x[2]}, length_);
  x[3] = tip.x();
  x[4] = tip.y();
}

}  // namespace rlx
