// The MuJoCo crane (plants/crane/) against Table 4.2 computed independently, its joint
// ranges, the hanging grapple, random actions, determinism and checkpoint / resume.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "core/config_error.hpp"
#include "core/env/env.hpp"
#include "core/random/distribution.hpp"
#include "core/random/rng.hpp"
#include "plants/crane/crane.hpp"

namespace {

using rlx::Crane;
constexpr double kPi = 3.14159265358979323846;

// 4x4 homogeneous matrices, row-major, written out by hand (not Eigen, not the plant's dh()).
using M4 = std::array<double, 16>;
M4 mul(const M4& a, const M4& b) {
  M4 c{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) c[4 * i + j] += a[4 * i + k] * b[4 * k + j];
  return c;
}
// Standard DH, eq. (4.2): Rz(theta) Tz(d) Tx(a) Rx(alpha), the closed form.
M4 dh(double th, double d, double a, double al) {
  const double ct = std::cos(th), st = std::sin(th), ca = std::cos(al), sa = std::sin(al);
  return {ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0, sa, ca, d, 0, 0, 0, 1};
}

// Table 4.2 at q: the frames 1..12 in F0, eq. (4.3) (11 and 12 branch off frame 8).
std::array<M4, 12> table_frames(const std::array<double, 8>& q) {
  const double rows[12][4] = {
      {q[0], 2.425, 0.1800, kPi / 2}, {q[1], 0, 3.4931, 0},          {q[2], 0, -0.3925, kPi / 2},
      {0, q[3] + 3.157, 0, 0},        {0, q[3], 0, -kPi / 2},        {q[4], 0, -0.2130, -kPi / 2},
      {q[5], 0, 0, -kPi / 2},         {q[6], 0.578, 0, 0},           {-kPi / 2, 0, 0.3402, kPi / 2},
      {kPi / 2, 0, 0.8566, 0},        {kPi / 2, 0, 0.3248, kPi / 2}, {kPi / 2, 0, 0.8566, 0}};
  std::array<M4, 12> f;
  M4 h = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  for (int i = 0; i < 10; ++i) {
    h = mul(h, dh(rows[i][0], rows[i][1], rows[i][2], rows[i][3]));
    f[static_cast<std::size_t>(i)] = h;
  }
  f[10] = mul(f[7], dh(rows[10][0], rows[10][1], rows[10][2], rows[10][3]));
  f[11] = mul(f[10], dh(rows[11][0], rows[11][1], rows[11][2], rows[11][3]));
  return f;
}

// Table 4.4 with l_theta = 0 and no offset.
constexpr std::array<double, 8> kInitial = {kPi / 2, 0.31, 0.79, 0.25, 0.47, kPi / 2, kPi / 2, 1.0};

// Table 4.4 with the q1 offset rand() = 0: q1 = pi/2 - l_theta (q1_from_log).
std::vector<double> initial_state(const Crane& c, double d = 0.5, double lr = 6.0,
                                  double ltheta = 0.0, double lphi = 0.0) {
  std::vector<double> x(Crane::kNumStates, 0.0);
  for (int k = 1; k < 8; ++k)
    x[static_cast<std::size_t>(k)] = kInitial[static_cast<std::size_t>(k)];
  x[Crane::kD] = d;
  x[Crane::kLr0] = lr;
  x[Crane::kLtheta0] = ltheta;
  x[Crane::kLphi0] = lphi;
  c.complete_state(x.data());
  return x;
}

rlx::EnvConfig crane_env_config() {
  rlx::EnvConfig cfg;
  cfg.max_steps = 1000;
  const std::array<const char*, 8> q = {"q1", "q2", "q3", "q4", "q5", "q6", "q7", "q8"};
  for (std::size_t k = 0; k < 8; ++k) {
    std::string v = std::to_string(kInitial[k]);
    cfg.init.emplace_back(q[k], rlx::parse_distribution(k == 0 ? "uniform(-0.1745, 0.1745)" : v));
  }
  cfg.init.emplace_back("d", rlx::parse_distribution("uniform(0.2, 0.8)"));
  cfg.init.emplace_back("l_r0", rlx::parse_distribution("uniform(5, 7)"));
  cfg.init.emplace_back("l_theta0", rlx::parse_distribution("uniform(-0.26, 0.26)"));
  cfg.init.emplace_back("l_phi0", rlx::parse_distribution("uniform(-1.57, 1.57)"));
  cfg.observe = {"q1",          "q2",    "q3",        "q4",        "q5",
                 "q6",          "q7",    "q8",        "l_r",       "l_theta",
                 "l_z",         "l_phi", "g_x - l_x", "g_y - l_y", "g_z - 0.5 - l_z",
                 "t1 + t2 + t3"};
  return cfg;
}

std::unique_ptr<rlx::Env> crane_env(const rlx::CraneParams& p = {}) {
  auto plant = std::make_unique<Crane>(p);
  auto integ = rlx::make_integrator({}, plant->info());
  return std::make_unique<rlx::Env>(std::move(plant), std::move(integ), 0.05, crane_env_config());
}

}  // namespace

TEST_CASE("crane: the MJCF chain equals Table 4.2 at the Table 4.4 pose (frames 1-12)",
          "[unit][crane]") {
  rlx::CraneParams absolute;
  absolute.q1_from_log = false;
  absolute.start_over_log = false;  // Table 4.4's joints as given
  const Crane crane(absolute);
  for (double q1 : {kPi / 2, kPi / 2 - 0.26, 0.3}) {
    std::array<double, 8> q = kInitial;
    q[0] = q1;
    auto x = initial_state(crane);
    for (int k = 0; k < 8; ++k) x[static_cast<std::size_t>(k)] = q[static_cast<std::size_t>(k)];
    crane.complete_state(x.data());
    const auto sim = crane.frames(x.data());
    const auto ref = table_frames(q);
    for (std::size_t i = 0; i < 12; ++i) {
      INFO("frame " << i + 1 << " q1 " << q1);
      for (int r = 0; r < 3; ++r) {
        CHECK(sim[i].translation()[r] == Approx(ref[i][4 * r + 3]).margin(1e-3));
        for (int c = 0; c < 3; ++c)
          CHECK(sim[i].linear()(r, c) == Approx(ref[i][4 * r + c]).margin(1e-6));
      }
    }
  }
  // The brief's hand check: the wrist at (0, 6.587, 0.691) m in F0.
  rlx::CraneParams table44;
  table44.start_over_log = false;
  const Crane over_log(table44);
  const auto f = over_log.frames(initial_state(over_log).data());
  CHECK(f[7].translation().x() == Approx(0.0).margin(1e-3));
  CHECK(f[7].translation().y() == Approx(6.587).margin(1e-3));
  CHECK(f[7].translation().z() == Approx(0.691).margin(1e-3));
}

TEST_CASE("crane: the telescope extends 2 q4 and the jaws open and close with q8",
          "[unit][crane]") {
  rlx::CraneParams absolute;
  absolute.q1_from_log = false;  // complete_state is called again below
  absolute.start_over_log = false;
  const Crane crane(absolute);
  auto x = initial_state(crane);
  x[0] = kPi / 2;
  const auto f0 = crane.frames(x.data());
  x[3] = 1.25;
  crane.complete_state(x.data());
  const auto f1 = crane.frames(x.data());
  // Rows 4 and 5 both carry q4 along the same axis: the wrist moves 2 x 1.0 m.
  CHECK((f1[4].translation() - f0[4].translation()).norm() == Approx(2.0).margin(1e-9));
  x[3] = 0.25;
  // At this pose the jaw plane is F0's x-z plane: jaw 1's tip (frame 10) at x = -0.340, jaw
  // 2's (frame 12) at +0.325 for q8 = 1 (Table 4.2).
  for (double q8 : {0.0, 1.0, 3.0}) {
    x[7] = q8;
    crane.complete_state(x.data());
    const auto f = crane.frames(x.data());
    const double x1 = f[9].translation().x(), x2 = f[11].translation().x();
    INFO("q8 = " << q8);
    if (q8 == 0.0) CHECK(x2 - x1 > 1.4);  // open: wide enough for a 0.8 m log
    if (q8 == 1.0) CHECK(x1 == Approx(-0.340).margin(1e-3));
    if (q8 == 1.0) CHECK(x2 == Approx(0.325).margin(1e-3));
    if (q8 == 3.0) CHECK(x1 > x2);  // closed: the tips have crossed
  }
}

TEST_CASE("crane: the passive joints hang the grapple vertically at rest", "[unit][crane]") {
  rlx::CraneParams table44;
  table44.start_over_log = false;  // Table 4.4's q2, q3, q5
  const Crane crane(table44);
  auto ws = crane.make_workspace();
  auto x = initial_state(crane, 0.5, 6.0, 0.4);  // the log away from the grapple
  // Start the passive joints off their hanging angles; damping brings them back.
  x[4] = 0.3;
  x[5] = kPi / 2 + 0.2;
  std::vector<double> next(x.size());
  const double u[6] = {0, 0, 0, 0, 0, 0};
  for (int s = 0; s < 400; ++s) {  // 20 s
    crane.discrete_step_with(ws.get(), x.data(), u, 0.05, next.data());
    x = next;
  }
  const auto f = crane.frames(x.data());
  // z8 points straight down: q5 = 0.47 and q6 = pi/2 are the hanging angles (brief check).
  CHECK(f[7].linear()(2, 2) < -std::cos(1.0 * kPi / 180));
  CHECK(x[4] == Approx(0.47).margin(0.02));
  CHECK(x[5] == Approx(kPi / 2).margin(0.02));
  CHECK(std::abs(x[Crane::kDq1 + 4]) < 1e-3);
}

TEST_CASE(
    "crane: random set points keep the state finite, the joints in range, bodies above ground",
    "[unit][crane]") {
  auto env = crane_env();
  rlx::Rng rng(7);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim()));
  env->reset(rng, obs.data());
  std::vector<double> a(6);
  const auto& info = env->plant().info();
  const int zmin = env->vars().find("z_min");
  REQUIRE(zmin >= 0);
  double lowest = 1e9;
  for (int s = 0; s < 1000; ++s) {
    if (s % 20 == 0)
      for (double& v : a) v = rng.uniform(-1.0, 1.0);  // held for 1 s, so joints reach stops
    env->step(a.data(), rng, obs.data());
    const auto& x = env->state();
    for (double v : x) REQUIRE(std::isfinite(v));
    for (std::size_t k = 0; k < 8; ++k) {
      if (k == 6) continue;
      INFO("q" << k + 1 << " step " << s);
      // Actuated joints: their servo references stop at the range (q1-q4: limit_margin beyond
      // it, as MuJoCo's stops). The passive q5, q6 swing into the soft stops under these jerky set
      // points: MuJoCo stiffens no constraint beyond a time constant of 2 physics_dt, so at the
      // 6.25 ms step the stops (solreflimit 0.005) act with 0.0125 s (measured overshoot 0.056;
      // 2.5 ms: < 0.03).
      const double tol =
          (k < 4 ? rlx::CraneParams{}.limit_margin : 0.0) + (k == 4 || k == 5 ? 0.1 : 0.02);
      REQUIRE(x[k] >= info.states[k].lo - tol);
      REQUIRE(x[k] <= info.states[k].hi + tol);
    }
    lowest = std::min(lowest, env->vars()[zmin]);
    REQUIRE(env->vars()[zmin] > -0.03);
  }
  CHECK(lowest < 5.0);  // the test exercised something
}

TEST_CASE("crane: same seed, same trajectory; checkpoint mid-episode resumes exactly",
          "[unit][crane]") {
  auto run = [](int steps, std::vector<double>* saved, int save_at) {
    auto env = crane_env();
    rlx::Rng rng(3);
    std::vector<double> obs(static_cast<std::size_t>(env->obs_dim())), a(6), traj;
    env->reset(rng, obs.data());
    for (int s = 0; s < steps; ++s) {
      if (s == save_at && saved) {
        *saved = env->save_state();
        // The rng too: the actions below come from it.
        saved->push_back(static_cast<double>(s));
      }
      for (double& v : a) v = std::sin(0.05 * s + v + 1.0);
      env->step(a.data(), rng, obs.data());
      traj.insert(traj.end(), obs.begin(), obs.end());
      traj.insert(traj.end(), env->state().begin(), env->state().end());
    }
    return traj;
  };
  const auto a = run(120, nullptr, -1);
  const auto b = run(120, nullptr, -1);
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);

  // Save at step 60, resume in a fresh env whose workspace has seen another episode.
  std::vector<double> saved;
  run(61, &saved, 60);
  saved.pop_back();
  auto env = crane_env();
  rlx::Rng rng(99);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim())), act(6), tail;
  env->reset(rng, obs.data());
  for (int s = 0; s < 5; ++s) env->step(act.data(), rng, obs.data());
  env->load_state(saved);
  // Re-create the actions of steps 60.. exactly as run() does (they depend on step and value).
  std::vector<double> a2(6);
  // run() updates its action vector cumulatively: replay steps 0..59 without stepping.
  for (int s = 0; s < 60; ++s)
    for (double& v : a2) v = std::sin(0.05 * s + v + 1.0);
  for (int s = 60; s < 120; ++s) {
    for (double& v : a2) v = std::sin(0.05 * s + v + 1.0);
    env->step(a2.data(), rng, obs.data());
    tail.insert(tail.end(), obs.begin(), obs.end());
    tail.insert(tail.end(), env->state().begin(), env->state().end());
  }
  const std::size_t per = tail.size() / 60;
  REQUIRE(a.size() == 120 * per);
  CHECK(std::memcmp(a.data() + 60 * per, tail.data(), tail.size() * sizeof(double)) == 0);
}

namespace {

// Steps the plant with zero set points for `seconds`; returns the log's largest speed over
// the last second.
double settle(const Crane& crane, std::vector<double>& x, double seconds) {
  auto ws = crane.make_workspace();
  std::vector<double> next(x.size());
  const double u[6] = {0, 0, 0, 0, 0, 0};
  const int steps = static_cast<int>(std::lround(seconds / 0.05));
  double vmax = 0;
  for (int s = 0; s < steps; ++s) {
    crane.discrete_step_with(ws.get(), x.data(), u, 0.05, next.data());
    x = next;
    if (s >= steps - 20)
      vmax = std::max(vmax, std::hypot(x[Crane::kLogVel], x[Crane::kLogVel + 1]));
  }
  return vmax;
}

// The log (d, l_phi0 = 0: along +y) rolling across its axis (+x) at v, as a push leaves it.
void push_log(std::vector<double>& x, double d, double v) {
  x[Crane::kLogVel] = v;
  x[Crane::kLogVel + 4] = v / (0.5 * d);  // rolling without slip: the angular velocity about y
}

}  // namespace

TEST_CASE("crane: a log pushed at 1 m/s on the ground stops within 0.5 m (rolling resistance)",
          "[unit][crane]") {
  rlx::CraneParams p;
  p.supports = false;
  p.start_over_log = false;  // the grapple 1.3 m up: clear of the rolling log
  for (double d : {0.2, 0.5, 0.8}) {
    INFO("d = " << d);
    const Crane crane(p);
    auto x = initial_state(crane, d, 6.0, 0.0, 0.0);
    const double x0 = x[Crane::kLogPos];
    push_log(x, d, 1.0);
    const double v_end = settle(crane, x, 6.0);
    const double travelled = x[Crane::kLogPos] - x0;
    std::printf("crane stop distance, ground, d = %.1f: %.3f m (speed at the end %.2g m/s)\n", d,
                travelled, v_end);
    CHECK(travelled > 0.05);
    CHECK(travelled < 0.5);
    CHECK(v_end < 0.01);
    CHECK(x[Crane::kLogPos + 2] == Approx(0.5 * d).margin(0.01));  // on the ground
  }
  // Without it (rolling_resistance = 0, the model before issue 29) the log rolls on.
  p.rolling_resistance = 0;
  const Crane free_rolling(p);
  auto x = initial_state(free_rolling, 0.5, 6.0, 0.0, 0.0);
  const double x0 = x[Crane::kLogPos];
  push_log(x, 0.5, 1.0);
  settle(free_rolling, x, 3.0);
  CHECK(x[Crane::kLogPos] - x0 > 2.5);
}

TEST_CASE(
    "crane: a log rests on the supports after a small push, and a knocked-off one lies "
    "beside them",
    "[unit][crane]") {
  rlx::CraneParams p;
  p.start_over_log = false;
  const Crane crane(p);
  for (double d : {0.3, 0.6}) {
    INFO("d = " << d);
    // A nudge: it rolls a little along the bars' tops and stays on them.
    auto x = initial_state(crane, d, 6.0, 0.0, 0.0);
    const double x0 = x[Crane::kLogPos];
    push_log(x, d, 0.5);
    CHECK(settle(crane, x, 5.0) < 0.01);
    CHECK(x[Crane::kLogPos + 2] == Approx(p.support_height + 0.5 * d).margin(0.01));
    CHECK(std::abs(x[Crane::kLogPos] - x0) < 0.45);  // the bars reach 0.5 m either side
    // Knocked off: 1.5 m/s across the bars; it falls off their end and stops near them.
    x = initial_state(crane, d, 6.0, 0.0, 0.0);
    push_log(x, d, 1.5);
    const double v_end = settle(crane, x, 8.0);
    const double off = x[Crane::kLogPos] - x0;
    std::printf(
        "crane knocked off the supports, d = %.1f: rests %.3f m from their centre line "
        "(%.3f m beyond the bars' end)\n",
        d, off, off - 0.5);
    CHECK(v_end < 0.01);
    CHECK(x[Crane::kLogPos + 2] == Approx(0.5 * d).margin(0.02));  // on the ground
    CHECK(off > 0.5);
    CHECK(off - 0.5 < 1.2);
  }
}

TEST_CASE("crane: the start puts the grapple over the log, jaw tips start_clearance above it",
          "[unit][crane]") {
  for (bool supports : {true, false}) {
    rlx::CraneParams p;
    p.supports = supports;
    const Crane crane(p);
    rlx::Rng rng(11);
    for (int e = 0; e < 40; ++e) {
      const double d = rng.uniform(0.2, 0.8), lr = rng.uniform(5, 7),
                   lth = rng.uniform(-0.26, 0.26);
      auto x = initial_state(crane, d, lr, lth, rng.uniform(-1.5, 1.5));
      INFO("supports " << supports << " d " << d << " l_r " << lr << " l_theta " << lth);
      const auto f = crane.frames(x.data());
      const double top = (supports ? p.support_height : 0.0) + d;
      const double tips =
          std::min(f[9].translation().z(), f[11].translation().z()) + p.base_height - p.jaw_radius;
      CHECK(tips - top == Approx(p.start_clearance).margin(1e-6));
      // Over the log: the wrist at the log's radius and azimuth (q1 offset 0 here).
      const Eigen::Vector3d w = f[7].translation();
      CHECK(std::hypot(w.x(), w.y()) == Approx(lr).margin(1e-6));
      CHECK(std::atan2(w.x(), w.y()) == Approx(lth).margin(1e-3));
      CHECK(f[7].linear()(2, 2) < -std::cos(0.1 * kPi / 180));  // hanging
      for (int k : {1, 2, 4}) {                                 // solved inside Table 4.1
        CHECK(x[static_cast<std::size_t>(k)] >= rlx::crane::kLower[static_cast<std::size_t>(k)]);
        CHECK(x[static_cast<std::size_t>(k)] <= rlx::crane::kUpper[static_cast<std::size_t>(k)]);
      }
      CHECK(x[3] == 0.25);  // Table 4.4's q4, q6, q7, q8 kept
      CHECK(x[5] == Approx(kPi / 2));
      // At rest: the solved pose is an equilibrium (the passive joints hang, the servos hold).
      const auto x0 = x;
      settle(crane, x, 1.0);
      CHECK(std::abs(x[4] - x0[4]) < 0.01);
      CHECK(std::abs(x[1] - x0[1]) < 0.01);
      CHECK(std::abs(x[Crane::kLogPos + 2] - x0[Crane::kLogPos + 2]) < 0.005);
    }
  }
  // A log out of reach is a ConfigError naming the key.
  const Crane crane;
  std::vector<double> x(Crane::kNumStates, 0.0);
  x[Crane::kD] = 0.5;
  x[Crane::kLr0] = 30.0;
  try {
    crane.complete_state(x.data());
    FAIL("no error");
  } catch (const rlx::ConfigError& e) {
    CHECK(e.key() == "plant.params.start_over_log");
  }
}
