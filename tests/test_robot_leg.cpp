// The MuJoCo stand-up robot (plants/robot_leg/): its layout and kinematics, the energy balance
// in free flight, the joint limits under full torque, rest poses, the quasi-static check of
// brief robot_leg_000.md section 2 (no static path joins lying and standing), determinism and
// checkpoint / resume. Measured numbers are printed and quoted in docs/plants.md.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <memory>
#include <vector>

#include "core/config_error.hpp"
#include "core/env/env.hpp"
#include "core/random/distribution.hpp"
#include "core/random/rng.hpp"
#include "core/sim/integrator.hpp"
#include "plants/robot_leg/robot_leg.hpp"

namespace {

using rlx::kInf;
using rlx::RobotLeg;
using rlx::RobotLegParams;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::vector<double> rest_state(const RobotLeg& leg, double phi, double hip = 0.0,
                               double knee = 0.0) {
  const auto& l = leg.layout();
  std::vector<double> x(static_cast<std::size_t>(l.n), 0.0);
  x[static_cast<std::size_t>(l.phi)] = phi;
  x[static_cast<std::size_t>(l.knee)] = knee;
  if (l.hip >= 0) x[static_cast<std::size_t>(l.hip)] = hip;
  leg.complete_state(x.data());
  return x;
}

// Steps the plant `steps` control periods of 0.01 s with the input u held.
void run(const RobotLeg& leg, std::vector<double>& x, const std::vector<double>& u, int steps,
         rlx::PlantWorkspace* ws) {
  std::vector<double> next(x.size());
  for (int s = 0; s < steps; ++s) {
    leg.discrete_step_with(ws, x.data(), u.data(), 0.01, next.data());
    x = next;
  }
}

std::vector<double> outputs(const RobotLeg& leg, const std::vector<double>& x) {
  std::vector<double> y(RobotLeg::kNumOutputs);
  leg.outputs(nullptr, x.data(), y.data());
  return y;
}

// Kinetic and potential energy of the three rods from the state, by hand (brief section 3's
// coordinates: link absolute angles phi, phi + theta2, phi + theta2 + theta1, each link's
// centre of mass at its midpoint, inertia m l^2 / 12, g = 9.81), independent of MuJoCo.
struct Energy {
  double kinetic = 0, potential = 0;
};
Energy energy(const RobotLegParams& p, const RobotLeg::Layout& l, const std::vector<double>& x) {
  auto at = [&x](int i) { return i >= 0 ? x[static_cast<std::size_t>(i)] : 0.0; };
  const double a[3] = {at(l.phi), at(l.phi) + at(l.knee), at(l.phi) + at(l.knee) + at(l.hip)};
  const double w[3] = {at(l.dphi), at(l.dphi) + at(l.dknee), at(l.dphi) + at(l.dknee) + at(l.dhip)};
  const double len[3] = {p.l1, p.l2, p.l3}, m[3] = {p.m1, p.m2, p.m3};
  double px = at(l.x), pz = at(l.z), vx = at(l.dx), vz = at(l.dz);
  Energy e;
  for (int i = 0; i < 3; ++i) {
    const double s = std::sin(a[i]), c = std::cos(a[i]);
    const double cvx = vx + 0.5 * len[i] * c * w[i], cvz = vz - 0.5 * len[i] * s * w[i];
    e.kinetic +=
        0.5 * m[i] * (cvx * cvx + cvz * cvz) + 0.5 * m[i] * len[i] * len[i] / 12 * w[i] * w[i];
    e.potential += m[i] * 9.81 * (pz + 0.5 * len[i] * c);
    px += len[i] * s;
    pz += len[i] * c;
    vx += len[i] * c * w[i];
    vz -= len[i] * s * w[i];
  }
  return e;
}

// ------------------------------------------------------------------ the quasi-static check

// A statically stable rest of the robot on the floor: the posture (hip, knee) at grid point
// `shape` and the orientation phi at which it lies on the floor with its centre of mass over
// the support of its floor contacts.
struct Rest {
  int shape;
  double phi;
};

struct QuasiStatic {
  int shapes = 0;
  std::vector<Rest> rests;
  std::vector<int> component;  // per rest
  std::vector<long> sizes;     // per component
  // The rests of the straight posture (hip, knee) = 0 nearest phi 0, pi/2, -pi/2 (within 10 deg).
  int upright = -1, back = -1, front = -1;
  long support_failures = 0;  // rests whose support interval does not hold the centre of mass
};

// Over a grid of postures (hip, knee) with step h_deg inside the joint ranges, the robot's
// stable rests on the floor, and the components of rests joined by quasi-static motion.
//
// For a posture held rigid, the height U(phi) of the centre of mass above the body's lowest
// point, as the body rests on the floor at orientation phi, is a potential: the statically
// stable rests are its local minima (two floor contacts with the centre of mass between them:
// the brief's criterion, checked for every rest found). U is sampled every dphi_deg over the
// full turn. A grid in phi instead of the minima would cut the rests' thin sheets into pieces
// (docs/plants.md). Rests at neighbouring postures (the 8 grid neighbours) are joined when
// their orientations differ by at most link_steps x h_deg: the rest's phi moves continuously
// with the posture, by about one step per posture step, so this joins every sheet and
// possibly more (which can only make a path appear, never hide one).
QuasiStatic quasi_static(const RobotLegParams& p, double h_deg, double dphi_deg,
                         double link_steps) {
  const RobotLeg leg(p);
  auto ws = leg.make_workspace();
  const auto& l = leg.layout();
  const int n1 = static_cast<int>(std::lround((p.hip_max - p.hip_min) / h_deg)) + 1;
  const int n2 = static_cast<int>(std::lround((p.knee_max - p.knee_min) / h_deg)) + 1;
  const int np = static_cast<int>(std::lround(360.0 / dphi_deg));
  std::vector<double> c(static_cast<std::size_t>(np)), s(c.size()), u(c.size());
  for (int i = 0; i < np; ++i) {
    c[static_cast<std::size_t>(i)] = std::cos(-kPi + i * dphi_deg * kDeg);
    s[static_cast<std::size_t>(i)] = std::sin(-kPi + i * dphi_deg * kDeg);
  }
  QuasiStatic q;
  q.shapes = n1 * n2;
  std::vector<std::vector<int>> at(static_cast<std::size_t>(q.shapes));
  std::vector<double> x(static_cast<std::size_t>(l.n), 0.0);
  using G = RobotLeg::Geometry;
  for (int j = 0; j < n1; ++j)
    for (int k = 0; k < n2; ++k) {
      x[static_cast<std::size_t>(l.hip)] = (p.hip_min + j * h_deg) * kDeg;
      x[static_cast<std::size_t>(l.knee)] = (p.knee_min + k * h_deg) * kDeg;
      const G g = leg.geometry(ws.get(), x.data());  // phi = 0, the root at the origin
      // The body turned by phi about the root (a rotation about +y): (x, z) -> (x cos + z sin,
      // -x sin + z cos); each feature's lowest point is its centre's height less its radius.
      auto lowest = [&](std::size_t i) {
        double z = kInf;
        for (int f = 0; f < G::kFeatures; ++f)
          z = std::min(z, -g.cx[f] * s[i] + g.cz[f] * c[i] - g.radius[f]);
        return z;
      };
      for (std::size_t i = 0; i < u.size(); ++i)
        u[i] = -g.x_com * s[i] + g.y_com * c[i] - lowest(i);
      for (int i = 0; i < np; ++i) {
        const auto ii = static_cast<std::size_t>(i);
        const double before = u[static_cast<std::size_t>((i + np - 1) % np)];
        const double after = u[static_cast<std::size_t>((i + 1) % np)];
        if (!(u[ii] < before && u[ii] <= after)) continue;
        // The brief's criterion at this rest: the centre of mass over the floor contacts
        // (within the height a grid step in phi makes over the body's length).
        G turned = g;
        for (int f = 0; f < G::kFeatures; ++f) {
          turned.cx[f] = g.cx[f] * c[ii] + g.cz[f] * s[ii];
          turned.cz[f] = -g.cx[f] * s[ii] + g.cz[f] * c[ii];
        }
        turned.x_com = g.x_com * c[ii] + g.y_com * s[ii];
        turned.y_com = -g.x_com * s[ii] + g.y_com * c[ii];
        const auto sup = RobotLeg::support_of(turned, 0.8 * std::sin(dphi_deg * kDeg));
        if (!(sup.x_lo <= sup.x_com && sup.x_com <= sup.x_hi && sup.x_hi > sup.x_lo))
          ++q.support_failures;
        at[static_cast<std::size_t>(j * n2 + k)].push_back(static_cast<int>(q.rests.size()));
        q.rests.push_back({j * n2 + k, -kPi + i * dphi_deg * kDeg});
      }
    }
  // Flood fill.
  q.component.assign(q.rests.size(), -1);
  const double join = link_steps * h_deg * kDeg;
  for (std::size_t r0 = 0; r0 < q.rests.size(); ++r0) {
    if (q.component[r0] >= 0) continue;
    const int id = static_cast<int>(q.sizes.size());
    q.sizes.push_back(0);
    std::deque<int> todo{static_cast<int>(r0)};
    q.component[r0] = id;
    while (!todo.empty()) {
      const Rest a = q.rests[static_cast<std::size_t>(todo.front())];
      todo.pop_front();
      ++q.sizes.back();
      const int j = a.shape / n2, k = a.shape % n2;
      for (int dj = -1; dj <= 1; ++dj)
        for (int dk = -1; dk <= 1; ++dk) {
          const int jj = j + dj, kk = k + dk;
          if (jj < 0 || jj >= n1 || kk < 0 || kk >= n2) continue;
          for (int b : at[static_cast<std::size_t>(jj * n2 + kk)]) {
            const auto bb = static_cast<std::size_t>(b);
            if (q.component[bb] >= 0) continue;
            if (std::abs(std::remainder(q.rests[bb].phi - a.phi, 2 * kPi)) > join) continue;
            q.component[bb] = id;
            todo.push_back(b);
          }
        }
    }
  }
  const int j0 = static_cast<int>(std::lround(-p.hip_min / h_deg));
  const int k0 = static_cast<int>(std::lround(-p.knee_min / h_deg));
  auto nearest = [&](double phi) {
    int best = -1;
    double d = kInf;
    for (int r : at[static_cast<std::size_t>(j0 * n2 + k0)]) {
      const double e =
          std::abs(std::remainder(q.rests[static_cast<std::size_t>(r)].phi - phi, 2 * kPi));
      if (e < d) {
        d = e;
        best = r;
      }
    }
    return d < 10 * kDeg ? best : -1;
  };
  q.upright = nearest(0.0);
  q.back = nearest(kPi / 2);
  q.front = nearest(-kPi / 2);
  return q;
}

int component_of(const QuasiStatic& q, int rest) {
  return q.component[static_cast<std::size_t>(rest)];
}
long size_of(const QuasiStatic& q, int rest) {
  return q.sizes[static_cast<std::size_t>(component_of(q, rest))];
}

// ------------------------------------------------------------------------------------ env

rlx::EnvConfig leg_env_config() {
  rlx::EnvConfig cfg;
  cfg.max_steps = 2000;
  cfg.init.emplace_back("phi", rlx::parse_distribution("normal(pi/2, pi/180)"));
  cfg.init.emplace_back("hip", rlx::parse_distribution("uniform(-0.2, 0)"));
  cfg.init.emplace_back("knee", rlx::parse_distribution("uniform(0, 0.2)"));
  cfg.observe = {"theta0", "theta1", "theta2", "dtheta0", "dtheta1", "dtheta2", "theta_m", "Y / L"};
  return cfg;
}

std::unique_ptr<rlx::Env> leg_env(const RobotLegParams& p = {}) {
  auto plant = std::make_unique<RobotLeg>(p);
  auto integ = rlx::make_integrator({}, plant->info());
  return std::make_unique<rlx::Env>(std::move(plant), std::move(integ), 0.01, leg_env_config());
}

}  // namespace

TEST_CASE("robot_leg: names, layout and the hip-locked variant", "[unit][robot_leg]") {
  const RobotLeg leg;
  const auto& info = leg.info();
  std::vector<std::string> states, inputs, outs;
  for (const auto& q : info.states) states.push_back(q.name);
  for (const auto& q : info.inputs) inputs.push_back(q.name);
  for (const auto& q : info.outputs) outs.push_back(q.name);
  CHECK(states == std::vector<std::string>{"x", "z", "phi", "knee", "hip", "dx", "dz", "dphi",
                                           "dknee", "dhip", "warm0", "warm1", "warm2", "warm3",
                                           "warm4", "t_up", "y_peak"});
  CHECK(inputs == std::vector<std::string>{"tau1", "tau2"});
  CHECK(outs == std::vector<std::string>{"theta0", "theta1", "theta2", "dtheta0", "dtheta1",
                                         "dtheta2", "theta_m", "Y", "L", "x_com", "y_com", "c_foot",
                                         "c_shank", "c_thigh", "c_trunk"});
  CHECK(outs.size() == static_cast<std::size_t>(RobotLeg::kNumOutputs));
  CHECK(info.inputs[0].hi == 3.0);
  CHECK(info.states[4].lo == Approx(-150 * kDeg));
  CHECK(info.states[3].hi == Approx(150 * kDeg));
  CHECK(leg.layout().n == leg.n_states());

  RobotLegParams locked;
  locked.hip_locked = true;
  const RobotLeg one(locked);
  std::vector<std::string> s1;
  for (const auto& q : one.info().states) s1.push_back(q.name);
  CHECK(s1 == std::vector<std::string>{"x", "z", "phi", "knee", "dx", "dz", "dphi", "dknee",
                                       "warm0", "warm1", "warm2", "warm3", "t_up", "y_peak"});
  REQUIRE(one.n_inputs() == 1);
  CHECK(one.info().inputs[0].name == "tau2");
  CHECK(one.layout().n == one.n_states());
  CHECK(one.layout().hip == -1);
  CHECK(one.info().outputs.size() == info.outputs.size());  // theta1 = dtheta1 = 0
  // Welded straight: the body at knee = 0 is as long as the full robot's.
  const auto y = outputs(one, rest_state(one, 0.0));
  CHECK(y[RobotLeg::kY] == Approx(0.65).margin(1e-12));
  CHECK(y[RobotLeg::kTheta1] == 0.0);

  // Inconsistent parameters are ConfigErrors naming one of them.
  RobotLegParams bad;
  bad.knee_min = 160;
  CHECK_THROWS_AS(RobotLeg(bad), rlx::ConfigError);
  bad = {};
  bad.contact_timeconst = 0.001;  // below 2 physics_dt
  CHECK_THROWS_AS(RobotLeg(bad), rlx::ConfigError);
}

TEST_CASE("robot_leg: kinematics of the upright and the lying poses, complete_state",
          "[unit][robot_leg]") {
  const RobotLeg leg;
  const auto& l = leg.layout();
  // Upright on the flat foot: head tip at L, centre of mass over the sole centre.
  auto up = rest_state(leg, 0.0);
  CHECK(up[static_cast<std::size_t>(l.z)] == Approx(0.0).margin(1e-15));
  auto y = outputs(leg, up);
  CHECK(y[RobotLeg::kL] == Approx(0.65));
  CHECK(y[RobotLeg::kY] == Approx(0.65).margin(1e-12));
  CHECK(y[RobotLeg::kThetaM] == Approx(0.0).margin(1e-12));
  // Centre of mass of the rods: (0.5 0.1 + 0.5 0.3 + 1.0 0.525) / 2.
  CHECK(y[RobotLeg::kYCom] == Approx(0.3625).margin(1e-12));
  CHECK(y[RobotLeg::kCFoot] == 1.0);
  CHECK(y[RobotLeg::kCShank] + y[RobotLeg::kCThigh] + y[RobotLeg::kCTrunk] == 0.0);
  CHECK(up[static_cast<std::size_t>(l.y_peak)] == Approx(0.65).margin(1e-12));
  // Lying on the back: head at +x, everything on the floor, the body's axis at link_radius.
  auto back = rest_state(leg, kPi / 2);
  y = outputs(leg, back);
  CHECK(y[RobotLeg::kY] == Approx(0.04).margin(1e-12));
  CHECK(y[RobotLeg::kXCom] == Approx(0.3625).margin(1e-12));
  CHECK(y[RobotLeg::kThetaM] == Approx(kPi / 2).margin(1e-12));
  for (int k = RobotLeg::kCFoot; k <= RobotLeg::kCTrunk; ++k) CHECK(y[k] == 1.0);
  // A bent pose, by hand: phi 0.3, knee 0.8, hip -1.1.
  auto bent = rest_state(leg, 0.3, -1.1, 0.8);
  y = outputs(leg, bent);
  const double z = bent[static_cast<std::size_t>(l.z)];
  const double head = z + 0.2 * std::cos(0.3) + 0.2 * std::cos(1.1) + 0.25 * std::cos(0.0);
  CHECK(y[RobotLeg::kY] == Approx(head).margin(1e-12));
  CHECK(y[RobotLeg::kTheta0] == 0.3);
  CHECK(y[RobotLeg::kTheta1] == -1.1);
  CHECK(y[RobotLeg::kTheta2] == 0.8);

  // complete_state rests any pose on the floor: lowest point at z = 0, warm start 0.
  rlx::Rng rng(5);
  auto ws = leg.make_workspace();
  for (int e = 0; e < 200; ++e) {
    std::vector<double> x(static_cast<std::size_t>(l.n), 0.0);
    x[static_cast<std::size_t>(l.phi)] = rng.uniform(-kPi, kPi);
    x[static_cast<std::size_t>(l.hip)] = rng.uniform(-150 * kDeg, 30 * kDeg);
    x[static_cast<std::size_t>(l.knee)] = rng.uniform(0.0, 150 * kDeg);
    x[static_cast<std::size_t>(l.z)] = rng.uniform(-1.0, 1.0);
    for (int k = 0; k < l.nv; ++k) x[static_cast<std::size_t>(l.warm + k)] = 1.0;
    leg.complete_state(x.data());
    INFO("pose " << e);
    CHECK(leg.support(ws.get(), x.data(), 0.0).z_min == Approx(0.0).margin(1e-12));
    for (int k = 0; k < l.nv; ++k) CHECK(x[static_cast<std::size_t>(l.warm + k)] == 0.0);
  }
}

TEST_CASE("robot_leg: energy is conserved in free flight without damping and limits",
          "[physics][robot_leg]") {
  RobotLegParams p;
  p.joint_damping = 0;
  p.hip_min = p.knee_min = -180;  // limits out of the way (the test checks they are not hit)
  p.hip_max = p.knee_max = 180;
  for (bool rk4 : {true, false}) {
    p.rk4 = rk4;
    const RobotLeg leg(p);
    const auto& l = leg.layout();
    auto ws = leg.make_workspace();
    std::vector<double> x(static_cast<std::size_t>(l.n), 0.0);
    // 20 m up, tumbling, the joints swinging: 1 s of flight never reaches the floor.
    const double q[5] = {0, 20, 0.3, 0.5, -0.7}, v[5] = {0.5, 1, 2, -3, 4};
    for (int k = 0; k < 5; ++k) {
      x[static_cast<std::size_t>(k)] = q[k];
      x[static_cast<std::size_t>(l.dx + k)] = v[k];
    }
    const Energy e0 = energy(p, l, x);
    double drift = 0, exchanged = 0;
    for (int s = 0; s < 100; ++s) {
      run(leg, x, {0.0, 0.0}, 1, ws.get());
      const Energy e = energy(p, l, x);
      drift = std::max(drift, std::abs(e.kinetic + e.potential - e0.kinetic - e0.potential));
      exchanged = std::max(exchanged, std::abs(e.potential - e0.potential));
      REQUIRE(std::abs(x[static_cast<std::size_t>(l.knee)]) < 170 * kDeg);
      REQUIRE(std::abs(x[static_cast<std::size_t>(l.hip)]) < 170 * kDeg);
    }
    REQUIRE(x[static_cast<std::size_t>(l.z)] > 10);
    const Energy e1 = energy(p, l, x);
    const double lost = e0.kinetic + e0.potential - e1.kinetic - e1.potential;
    std::printf(
        "robot_leg energy, %s: kinetic %.4f J at the start, %.3f J exchanged with gravity, "
        "largest drift %.3e J (%.2e of the exchange), lost at 1 s %.4f J\n",
        rk4 ? "rk4" : "euler", e0.kinetic, exchanged, drift, drift / exchanged, lost);
    if (rk4) {
      // Measured 1.6e-11 J: the energy of MuJoCo's model and of the hand formula agree.
      CHECK(drift < 1e-8);
    } else {
      // Semi-implicit Euler is first order: in free fall the height lags the exact one by
      // g t physics_dt / 2, so the energy falls by M g^2 t physics_dt / 2 = 0.096 J in 1 s
      // (measured lost 0.090 J, drift 1.2e-3 of the exchange).
      const double predicted = 2.0 * 9.81 * 9.81 * 1.0 * 0.001 / 2;
      CHECK(lost == Approx(predicted).epsilon(0.15));
      CHECK(drift / exchanged < 2e-3);
    }
  }
}

TEST_CASE("robot_leg: the joint limits hold under full torque", "[physics][robot_leg]") {
  const RobotLeg leg;
  const auto& l = leg.layout();
  const auto& p = leg.params();
  auto ws = leg.make_workspace();
  double worst = 0, steady = 0, fastest = 0;
  for (bool air : {false, true})
    for (double s1 : {-1.0, 1.0})
      for (double s2 : {-1.0, 1.0}) {
        auto x = rest_state(leg, air ? 0.0 : kPi / 2, -1.0, 1.0);
        if (air) x[static_cast<std::size_t>(l.z)] = 10;
        double over = 0;
        for (int s = 0; s < 100; ++s) {
          run(leg, x, {3 * s1, 3 * s2}, 1, ws.get());
          const double knee = x[static_cast<std::size_t>(l.knee)];
          const double hip = x[static_cast<std::size_t>(l.hip)];
          over = std::max({over, p.knee_min * kDeg - knee, knee - p.knee_max * kDeg,
                           p.hip_min * kDeg - hip, hip - p.hip_max * kDeg});
          fastest = std::max({fastest, std::abs(x[static_cast<std::size_t>(l.dknee)]),
                              std::abs(x[static_cast<std::size_t>(l.dhip)])});
        }
        worst = std::max(worst, over);
        // At rest against both stops after 1 s: the soft constraint's steady violation.
        const double knee_stop = s2 > 0 ? p.knee_max : p.knee_min;
        const double hip_stop = s1 > 0 ? p.hip_max : p.hip_min;
        steady = std::max({steady, std::abs(x[static_cast<std::size_t>(l.knee)] / kDeg - knee_stop),
                           std::abs(x[static_cast<std::size_t>(l.hip)] / kDeg - hip_stop)});
      }
  std::printf(
      "robot_leg limits at full torque: overshoot %.3f deg (impact speeds up to %.1f rad/s), "
      "steady %.3f deg\n",
      worst / kDeg, fastest, steady);
  // Measured 1.94 deg at 68 rad/s (the physics step moves such a joint 3.9 deg), 0.06 steady.
  CHECK(worst < 2.5 * kDeg);
  CHECK(steady < 0.1);
}

TEST_CASE("robot_leg: rest poses stay put with zero torque", "[physics][robot_leg]") {
  const RobotLeg leg;
  const auto& l = leg.layout();
  auto ws = leg.make_workspace();
  auto at = [&l](const std::vector<double>& x, int i) { return x[static_cast<std::size_t>(i)]; };
  // Lying on the back and on the front: 2 s without a move.
  for (double phi : {kPi / 2, -kPi / 2}) {
    INFO("lying at phi " << phi);
    auto x = rest_state(leg, phi);
    double ymax = 0;
    for (int s = 0; s < 200; ++s) {
      run(leg, x, {0.0, 0.0}, 1, ws.get());
      ymax = std::max(ymax, outputs(leg, x)[RobotLeg::kY]);
    }
    CHECK(std::abs(at(x, l.phi) - phi) < 1e-4);
    CHECK(std::abs(at(x, l.knee)) < 1e-4);
    CHECK(std::abs(at(x, l.hip)) < 1e-4);
    CHECK(std::abs(at(x, l.x)) < 1e-5);
    CHECK(ymax < 0.0401);
    CHECK(at(x, l.t_up) == 0.0);
    CHECK(at(x, l.y_peak) < 0.0401);
    // Sunk into the soft floor by a few micrometres (measured 4 um).
    const double zmin = leg.support(ws.get(), x.data(), 0.0).z_min;
    CHECK(zmin < 0.0);
    CHECK(zmin > -2e-5);
  }
  // Upright, straight, on the flat foot: an equilibrium, but an unstable one (an inverted
  // double pendulum on the free hip and the knee's stop): rounding-level asymmetries of the
  // contact solution (1e-12 rad after the first step) grow as e^(15 t): the knee flexes and the
  // hip folds. It stands 1 s with zero torque from an exact start (measured: the hip at -1e-5
  // rad at 1 s, fallen at 1.8 s); standing longer needs control.
  {
    auto x = rest_state(leg, 0.0);
    double ymin = 1;
    for (int s = 0; s < 100; ++s) {
      run(leg, x, {0.0, 0.0}, 1, ws.get());
      ymin = std::min(ymin, outputs(leg, x)[RobotLeg::kY]);
    }
    CHECK(ymin > 0.65 - 1e-4);
    CHECK(std::abs(at(x, l.hip)) < 1e-3);
    // t_up counted every step (Y >= 0.9 L), y_peak = L.
    CHECK(at(x, l.t_up) == Approx(1.0).margin(1e-9));
    CHECK(at(x, l.y_peak) == Approx(0.65).margin(1e-4));
  }
  // Standing folded, both joints against their stops (knee straight at 0, trunk folded down to
  // the hip's -150 deg), the centre of mass over the foot: statically stable, 2 s with zero
  // torque.
  {
    auto x = rest_state(leg, 0.0, -150 * kDeg, 0.0);
    const double y0 = outputs(leg, x)[RobotLeg::kY];
    CHECK(std::abs(outputs(leg, x)[RobotLeg::kXCom]) < 0.04);  // over the 0.08 m foot
    for (int s = 0; s < 200; ++s) run(leg, x, {0.0, 0.0}, 1, ws.get());
    CHECK(std::abs(at(x, l.phi)) < 1e-3);
    CHECK(std::abs(at(x, l.knee)) < 0.1 * kDeg);
    CHECK(std::abs(at(x, l.hip) + 150 * kDeg) < 0.1 * kDeg);
    CHECK(outputs(leg, x)[RobotLeg::kY] == Approx(y0).margin(1e-3));
    CHECK(at(x, l.t_up) == 0.0);  // its head is low
  }
  // The one-joint robot lying on its back stays too.
  RobotLegParams locked;
  locked.hip_locked = true;
  const RobotLeg one(locked);
  auto ws1 = one.make_workspace();
  auto x = rest_state(one, kPi / 2);
  run(one, x, {0.0}, 200, ws1.get());
  CHECK(std::abs(at(x, one.layout().phi) - kPi / 2) < 1e-4);
  CHECK(outputs(one, x)[RobotLeg::kY] < 0.0401);
}

TEST_CASE("robot_leg: no quasi-static path joins lying and standing (brief section 2)",
          "[physics][robot_leg]") {
  const RobotLegParams p;
  const QuasiStatic q = quasi_static(p, 2.5, 0.25, 3.0);
  REQUIRE(q.upright >= 0);
  REQUIRE(q.back >= 0);
  REQUIRE(q.front >= 0);
  // Standing on the flat foot and lying flat (the plate as wide as the links) are exact rests.
  CHECK(q.rests[static_cast<std::size_t>(q.upright)].phi == Approx(0.0).margin(1e-9));
  CHECK(q.rests[static_cast<std::size_t>(q.back)].phi == Approx(kPi / 2).margin(1e-9));
  CHECK(q.rests[static_cast<std::size_t>(q.front)].phi == Approx(-kPi / 2).margin(1e-9));
  std::printf(
      "robot_leg quasi-static: %d postures (2.5 deg), %zu stable rests (phi every 0.25 deg), %zu "
      "components; standing %ld rests, lying on the back %ld, on the front %ld; "
      "support check failures %ld\n",
      q.shapes, q.rests.size(), q.sizes.size(), size_of(q, q.upright), size_of(q, q.back),
      size_of(q, q.front), q.support_failures);
  CHECK(q.support_failures == 0);
  CHECK(component_of(q, q.back) != component_of(q, q.upright));
  CHECK(component_of(q, q.front) != component_of(q, q.upright));
  // The standing component is the flat foot alone (phi = 0 in every rest of it).
  for (std::size_t r = 0; r < q.rests.size(); ++r)
    if (q.component[r] == component_of(q, q.upright)) REQUIRE(std::abs(q.rests[r].phi) < 1e-9);
  // Still apart when rests 20 deg apart are joined (8 posture steps).
  const QuasiStatic loose = quasi_static(p, 2.5, 0.25, 8.0);
  CHECK(component_of(loose, loose.back) != component_of(loose, loose.upright));
  CHECK(component_of(loose, loose.front) != component_of(loose, loose.upright));
  // The check finds a path where one exists: a 0.16 m foot (twice the brief's) carries the
  // centre of mass in a deep squat with the buttocks on the floor, and sitting back joins
  // lying (docs/plants.md).
  RobotLegParams big_foot;
  big_foot.foot_length = 0.16;
  const QuasiStatic b = quasi_static(big_foot, 2.5, 0.25, 3.0);
  REQUIRE(b.upright >= 0);
  REQUIRE(b.back >= 0);
  CHECK(component_of(b, b.back) == component_of(b, b.upright));
}

TEST_CASE("robot_leg: same seed, same bytes; a checkpoint mid-trajectory resumes exactly",
          "[unit][robot_leg]") {
  // Through the env: actions from a fixed sequence, the state and observation recorded.
  auto record = [](int steps, std::vector<double>* saved, int save_at) {
    auto env = leg_env();
    rlx::Rng rng(3);
    std::vector<double> obs(static_cast<std::size_t>(env->obs_dim())), a(2), traj;
    env->reset(rng, obs.data());
    for (int s = 0; s < steps; ++s) {
      if (s == save_at && saved) *saved = env->save_state();
      a[0] = std::sin(0.07 * s);
      a[1] = std::cos(0.05 * s);
      env->step(a.data(), rng, obs.data());
      traj.insert(traj.end(), obs.begin(), obs.end());
      traj.insert(traj.end(), env->state().begin(), env->state().end());
    }
    return traj;
  };
  const auto a = record(300, nullptr, -1);
  const auto b = record(300, nullptr, -1);
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);

  // Save at step 150, resume in a fresh env whose workspace has stepped another episode.
  std::vector<double> saved;
  record(151, &saved, 150);
  auto env = leg_env();
  rlx::Rng rng(99);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim())), act(2, 0.5), tail;
  env->reset(rng, obs.data());
  for (int s = 0; s < 7; ++s) env->step(act.data(), rng, obs.data());
  env->load_state(saved);
  for (int s = 150; s < 300; ++s) {
    act[0] = std::sin(0.07 * s);
    act[1] = std::cos(0.05 * s);
    env->step(act.data(), rng, obs.data());
    tail.insert(tail.end(), obs.begin(), obs.end());
    tail.insert(tail.end(), env->state().begin(), env->state().end());
  }
  const std::size_t per = tail.size() / 150;
  REQUIRE(a.size() == 300 * per);
  CHECK(std::memcmp(a.data() + 150 * per, tail.data(), tail.size() * sizeof(double)) == 0);

  // At the plant: the state vector alone is the checkpoint (a copy continued in another
  // workspace gives the bytes of the run that never stopped).
  const RobotLeg leg;
  auto w1 = leg.make_workspace(), w2 = leg.make_workspace();
  auto x = rest_state(leg, kPi / 2 + 0.01, -0.1, 0.1);
  std::vector<double> next(x.size()), copy;
  std::vector<std::vector<double>> straight;
  for (int s = 0; s < 200; ++s) {
    const double u[2] = {3 * std::sin(0.1 * s), -3 * std::cos(0.13 * s)};
    if (s == 100) copy = x;
    leg.discrete_step_with(w1.get(), x.data(), u, 0.01, next.data());
    x = next;
    if (s >= 100) straight.push_back(x);
  }
  run(leg, x, {1.0, 1.0}, 5, w2.get());  // w2 has seen another state
  for (int s = 100; s < 200; ++s) {
    const double u[2] = {3 * std::sin(0.1 * s), -3 * std::cos(0.13 * s)};
    leg.discrete_step_with(w2.get(), copy.data(), u, 0.01, next.data());
    copy = next;
    REQUIRE(std::memcmp(copy.data(), straight[static_cast<std::size_t>(s - 100)].data(),
                        copy.size() * sizeof(double)) == 0);
  }
}

TEST_CASE("robot_leg: the monitors t_up and y_peak follow the trajectory", "[unit][robot_leg]") {
  const RobotLeg leg;
  const auto& l = leg.layout();
  auto ws = leg.make_workspace();
  // Thrown straight up from lying: y_peak is the highest head height seen at a step's end.
  auto x = rest_state(leg, kPi / 2);
  x[static_cast<std::size_t>(l.dz)] = 2.0;
  double highest = 0;
  for (int s = 0; s < 60; ++s) {
    run(leg, x, {0.0, 0.0}, 1, ws.get());
    highest = std::max(highest, outputs(leg, x)[RobotLeg::kY]);
    CHECK(x[static_cast<std::size_t>(l.t_up)] == 0.0);
  }
  CHECK(x[static_cast<std::size_t>(l.y_peak)] == highest);
  CHECK(highest > 0.2);
  // Upright: t_up grows by dt; pushed over, it resets to 0.
  auto up = rest_state(leg, 0.0);
  run(leg, up, {0.0, 0.0}, 30, ws.get());
  CHECK(up[static_cast<std::size_t>(l.t_up)] == Approx(0.3).margin(1e-12));
  up[static_cast<std::size_t>(l.dphi)] = 3.0;
  run(leg, up, {0.0, 0.0}, 100, ws.get());
  CHECK(up[static_cast<std::size_t>(l.t_up)] == 0.0);
}
