// Is the stand-up of the robot_leg plant (plants/robot_leg/, default RobotLegParams: 0.2/0.2/
// 0.25 m, 0.5/0.5/1.0 kg, 8 cm rigid foot, +-3 N m) possible with a scripted controller? Answer
// so far: NO ROBUST SCRIPT WAS FOUND from lying on the back; the second half (crouch -> stand ->
// stay) is easy and robust. About 75 minutes of search, summarised here.
//
// Controller searched: time-switched joint keyframes (hip, knee, duration) tracked by
// tau = clip(Kp (q_ref - q) - Kd qdot, +-3 N m), then the stand-up law below, switched on
// arrival in a crouch (|pitch| <= 0.15 rad, |x_com - x_sole| <= 3.5 cm, knee <= 1 rad,
// |dphi| <= 1.5 rad/s). Stand-up law: the knee reference ramps to 0 at 0.3 rad/s, the trunk's
// absolute angle follows the static balance map a(k) = asin(-2 sin k) (trunk horizontal for
// k >= 30 deg), which keeps the centre of mass over the sole centre with the shank vertical;
// Kp = 20 N m/rad, Kd = 0.2 N m s/rad (Kd >= 1 is unstable at the 10 ms control period).
//
// Why it is hard (statics, phi = 0, foot flat): x_com - x_sole = 0.125 sin k + 0.0625 sin(k+h)
// [m]; with the hip at its -150 deg limit it stays >= 4 cm (behind the heel) for knee >= 55 deg,
// so a balanced crouch has the hip >= 0.31 m above the floor; sitting in the tuck (phi ~ 0-20,
// knee 140, hip -150) the centre of mass is 7-11 cm behind the sole centre, the buttocks carry
// it, and a knee extension strong enough to lift the hip (about 2 N m) tips the flat foot back
// (its centre of pressure has only +-4 cm).
//
// What was tried, best head heights Y (lying 0.04 m, sitting 0.29 m, 0.9 L = 0.585 m):
// - Hand sequences: sit-up (hip -90), tuck (hip -150, knee 135-150), rocking the tucked ball,
//   tuck then knee extension timed on the roll: the robot sits or rolls back, Y <= 0.30 m. The
//   rocking ball does land robustly in a squat-sit on the flat foot (phi ~ 2 deg), never in a
//   balanced crouch.
// - Random search and cross-entropy search (population 24, 5 keyframes + Kp, Kd; 100-150
//   generations, several seeds): the successes found are chaotic flailing / somersault
//   trajectories (shank rates up to 27 rad/s, the body briefly airborne). One stood for 6 s in
//   a scratch copy of the model but not in the plant (a last-bit difference in the initial
//   height suffices); 0 of 20 runs succeed with +-0.1 deg on the keyframes.
// - Searched on the plant itself, the best (kept here, not as a test: it is chaotic): crouch at 2.49 s, head
//   peak 0.653 m (1.004 L), upright only 0.33 s, then falls; under +-0.3 deg perturbations its
//   peak is typically 0.30 m (0.17-0.57 m over 20 runs).
// - Searches scoring the mean over 3 perturbed copies (initial pitch +-0.3 deg, Kp +-1 %):
//   best mean head peak 0.44-0.48 m (0.68-0.74 L), no success.
// - Parameters: at tau1_max = tau2_max = 5 N m the search found a plant-exact stand-up (a
//   backward somersault from the back landing in the crouch at 0.54 s, head above 0.9 L from
//   about 1.4 s, 6 s upright), but it is as fragile (0 of 20 with +-0.5 deg). No parameter
//   change was found that makes a ROBUST script work; the foot length is the quasi-static
//   lever (the crouch bound above is 0.04 = foot_length / 2; at 0.16 m a static path exists,
//   which the brief section 2 rules out), so more torque or a longer foot are what to try next.
//
//
// Parameter study (second session, scratch /tmp/stand2). Quasi-static check of
// tests/test_robot_leg.cpp (2.5 deg postures, phi every 0.25 deg, link 3 steps; also 8 steps):
// stable rests / components / standing component size, lying on the back joined to standing?
//   foot 0.08: 13613 / 4 / 827 no;  0.10: 13710 / 4 / 1024 no;  0.12: 13785 / 4 / 1210 no;
//   0.14: 13829 / 5 / 1367 no;  0.16: 13905 / 4 / 7993 YES (as before); the same with link 8 and
//   with m3 = 0.6 kg (0.16 joins, 0.08-0.14 do not).
// A stand-up from lying that is ROBUST to the start: two phases. (1) Time-switched keyframes
// (hip, knee) = (-90, 0) 1 s [sit up], (-135, 90) 1 s [knees up], (-150, 150) 1 s [squat]: the
// robot ends at rest in the same squat on the toe and the buttocks whatever the start (checked
// at feet 0.10 and 0.14 m: phi -4.9 resp. -4.5 deg, knee 149.8-150, hip -150, centre of mass
// 5.1-5.3 cm behind the sole centre, the same to 0.1 deg over the starts): the static squat
// erases the start's perturbation.
// (2) From the squat, four keyframes switched by time or by the pitch crossing a threshold, then
// the stand-up law above with centre of mass feedback (trunk reference a(k) - Kc e), switched on
// at |pitch| <= 0.15 rad, |e| <= foot/2 - 5 mm, knee <= 2.25-2.46 rad, |dphi| <= 1.5 rad/s.
// Phase 2 was searched by cross-entropy (24 x 4 starts per generation, 60 generations); the
// searched numbers are in the test cases below. Starts from the scenario's distribution
// (phi ~ N(pi/2, 1 deg), hip ~ N(0, 1 deg), knee ~ U(0, 1 deg)), k of 20 standing:
//   foot 0.08, 3 N m: no stand-up found (one search);  0.10, 3 N m: none (upright
//   about 0.3 s at best);  0.10, 4 N m: 20 / 20 (38 / 40; 34 / 40 with 10 deg start noise);
//   0.10, 5 N m: 12 / 20 (one search);  0.12, 3 N m: none (upright about 1 s at best);
//   0.14, 5 N m: 19 / 20 (37 / 40).  Not searched: 0.12 at 4-5, 0.14 at 3-4 N m.
// The catch at 0.10 m / 4 N m: the rise is a knife edge in the CONTROLLER's numbers, not in the
// start: 0 of 40 stand with N(0, 0.5 deg) on the rise keyframes' angles, 2 of 40 with 2 % on Kp,
// 10 of 20 with the numbers rounded to 0.1 deg. At 0.14 m / 5 N m it is robust in both senses
// (31 / 40 with 0.5 deg keyframe noise, 27 / 40 with 2 % Kp). A robustified search at 0.10 / 4
// (scoring 6 copies with 0.5 deg keyframe noise and 2 % Kp, 80 generations) found nothing better
// than about 1 in 6. Peak torques: saturated (4 resp. 5 N m) in the rise. Time: the law takes
// over at 3.24-3.76 s, the head first reaches 0.9 L at 3.3-3.6 s, 6 s upright at 9.6-9.8 s.
//
// The first test case asserts the robust half (stand-up law from three crouches); the best
// from-lying script at the defaults is described above, not tested (its numbers are chaotic:
// any change to the plant or to MuJoCo moves them); the other two assert the two-phase stand-up at foot 0.10 m / 4 N m (the first
// candidate, in the order foot 0.10, 0.12, 0.14 x torque 3, 4, 5, that stands from >= 16 of
// 20 perturbed starts) and at 0.14 m / 5 N m (also with keyframe noise).
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

#include "plants/robot_leg/robot_leg.hpp"

namespace {

using rlx::RobotLeg;
using rlx::RobotLegParams;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kDt = 0.01;

constexpr double kNoPitch = 1e9;

// A keyframe ends after duration_s, or (from 30 ms on) when the pitch phi crosses pitch_deg:
// phi <= pitch_deg with pitch_dir < 0, phi >= pitch_deg with pitch_dir > 0.
struct Keyframe {
  double hip_deg, knee_deg, duration_s;
  double pitch_deg = kNoPitch;
  int pitch_dir = -1;
};

// The scripted controller: open-loop keyframes tracked by a saturated PD law, switched by time,
// then (once the robot crouches on its flat foot) the stand-up law.
struct Script {
  std::vector<Keyframe> keys;
  double kp = 20, kd = 0.2;              // keyframe tracking [N m/rad], [N m s/rad]
  double up_rate = 0.3;                  // knee straightening rate of the stand-up [rad/s]
  double up_kp = 20, up_kd = 0.2;        // stand-up gains
  double up_kc = 0;                      // trunk lean per centre of mass offset [rad/m]
  double crouch_knee_max = 1.0;          // the law takes over at knee <= this [rad]
  double crouch_e_max = 0.035;           // and |x_com - x_sole| <= this [m]
};

struct Outcome {
  double t_first_up = -1;  // first time the head reached 0.9 L [s]
  double t_stand = -1;     // time at which the head had been 6 s continuously above 0.9 L [s]
  double t_crouch = -1;    // time the stand-up law took over [s]
  double y_peak = 0;       // highest head height [m]
  double up_longest = 0;   // longest continuous time with the head at or above 0.9 L [s]
  double tau_hip_peak = 0, tau_knee_peak = 0;  // largest |torque| commanded (after clipping)
};

double sat(double u, double lim) { return std::clamp(u, -lim, lim); }

// Trunk absolute angle that puts the centre of mass over the sole centre for a straight shank
// (phi = 0) and knee angle k, at the default geometry: x_com = (0.125 sin k + 0.0625 sin a) = 0.
double trunk_for_balance(double k) {
  const double s = -2.0 * std::sin(k);
  return s <= -1.0 ? -kPi / 2 : std::asin(s);
}

Outcome run_script(const RobotLeg& leg, const Script& c, double t_max, bool print = false,
                   double phi0 = kPi / 2, double knee0 = 0, double hip0 = 0) {
  const auto& l = leg.layout();
  const RobotLegParams& p = leg.params();
  const double length = p.l1 + p.l2 + p.l3;
  std::vector<double> x(static_cast<std::size_t>(l.n), 0.0), next(x.size()),
      y(RobotLeg::kNumOutputs);
  x[static_cast<std::size_t>(l.phi)] = phi0;  // at rest on the floor (default: lying on the back)
  x[static_cast<std::size_t>(l.knee)] = knee0;
  x[static_cast<std::size_t>(l.hip)] = hip0;
  leg.complete_state(x.data());
  auto ws = leg.make_workspace();
  auto at = [&x](int i) { return x[static_cast<std::size_t>(i)]; };

  Outcome o;
  std::size_t key = 0;
  double t_key = 0, knee_ref = 0, t_up = 0;
  bool standing_up = false;
  const int steps = static_cast<int>(std::lround(t_max / kDt));
  for (int i = 0; i < steps; ++i) {
    const double t = i * kDt;
    leg.outputs(ws.get(), x.data(), y.data());
    const double phi = at(l.phi), knee = at(l.knee), hip = at(l.hip);
    const double e = y[RobotLeg::kXCom] - at(l.x);  // centre of mass ahead (-) / behind (+) sole
    if (!standing_up) {
      const double wrapped = std::remainder(phi, 2 * kPi);
      if (std::abs(wrapped) <= 0.15 && std::abs(e) <= c.crouch_e_max && knee <= c.crouch_knee_max &&
          std::abs(at(l.dphi)) <= 1.5) {
        standing_up = true;
        knee_ref = knee;
        o.t_crouch = t;
      }
    }
    double tau_hip, tau_knee;
    if (standing_up) {
      knee_ref = std::max(0.0, knee_ref - c.up_rate * kDt);
      const double hip_ref = std::clamp(trunk_for_balance(knee_ref) - c.up_kc * e - knee_ref,
                                        p.hip_min * kDeg, 0.5);
      tau_hip = c.up_kp * (hip_ref - hip) - c.up_kd * at(l.dhip);
      tau_knee = c.up_kp * (knee_ref - knee) - c.up_kd * at(l.dknee);
    } else {
      auto pitch_crossed = [&](const Keyframe& k) {
        if (k.pitch_deg == kNoPitch || t - t_key < 0.03) return false;
        return k.pitch_dir < 0 ? phi <= k.pitch_deg * kDeg : phi >= k.pitch_deg * kDeg;
      };
      while (key + 1 < c.keys.size() &&
             (t - t_key >= c.keys[key].duration_s || pitch_crossed(c.keys[key]))) {
        ++key;
        t_key = t;
      }
      tau_hip = c.kp * (c.keys[key].hip_deg * kDeg - hip) - c.kd * at(l.dhip);
      tau_knee = c.kp * (c.keys[key].knee_deg * kDeg - knee) - c.kd * at(l.dknee);
    }
    const std::array<double, 2> u = {sat(tau_hip, p.tau1_max), sat(tau_knee, p.tau2_max)};
    o.tau_hip_peak = std::max(o.tau_hip_peak, std::abs(u[0]));
    o.tau_knee_peak = std::max(o.tau_knee_peak, std::abs(u[1]));
    leg.discrete_step_with(ws.get(), x.data(), u.data(), kDt, next.data());
    x = next;
    leg.outputs(ws.get(), x.data(), y.data());
    const double head = y[RobotLeg::kY];
    o.y_peak = std::max(o.y_peak, head);
    t_up = head >= 0.9 * length ? t_up + kDt : 0.0;
    if (t_up > 0 && o.t_first_up < 0) o.t_first_up = t + kDt;
    o.up_longest = std::max(o.up_longest, t_up);
    if (print && i % 5 == 0)
      std::printf("t=%.2f key=%zu up=%d phi=%7.1f knee=%6.1f hip=%7.1f Y=%.3f e=%+.3f\n", t, key,
                  standing_up, at(l.phi) / kDeg, at(l.knee) / kDeg, at(l.hip) / kDeg, head, e);
    if (t_up >= 6.0 - 1e-9) {
      o.t_stand = t + kDt;
      break;
    }
  }
  return o;
}

}  // namespace

TEST_CASE("robot_leg: from a crouch on the flat foot the stand-up law stands and stays up",
          "[robot_leg][standup]") {
  // The second half of any stand-up: shank vertical (foot flat), knee bent, trunk horizontal
  // forward, the centre of mass over the sole. This part is robust (every crouch below, gains
  // 10-20 N m/rad with 0.1-0.4 N m s/rad all work in the search); getting INTO such a crouch from
  // lying is what no robust script was found for (header).
  const RobotLeg leg;
  const double length = leg.params().l1 + leg.params().l2 + leg.params().l3;
  Script c;  // no keyframes: the stand-up law takes over at once
  c.keys = {{-120, 30, 1.0}};
  for (const auto& [knee, hip] : {std::pair{30.0, -120.0}, std::pair{40.0, -130.0},
                                  std::pair{20.0, -63.0}}) {
    const Outcome o = run_script(leg, c, 20.0, false, 0.0, knee * kDeg, hip * kDeg);
    std::printf("standup from crouch knee %.0f hip %.0f deg: law at %.2f s, head at 0.9 L at "
                "%.2f s, 6 s upright at %.2f s, peak |tau| hip %.2f knee %.2f N m\n",
                knee, hip, o.t_crouch, o.t_first_up, o.t_stand, o.tau_hip_peak, o.tau_knee_peak);
    INFO("crouch knee " << knee << " hip " << hip);
    CHECK(o.t_crouch == 0.0);
    CHECK(o.t_stand > 0);
    CHECK(o.t_stand <= 20.0);
    CHECK(o.y_peak >= 0.9 * length);
  }
}


namespace {

// The scenario's start distribution (lying on the back): phi ~ N(pi/2, 1 deg), hip ~ N(0, 1 deg),
// knee ~ U(0, 1 deg).
struct Start {
  double phi, hip, knee;
};
Start draw_start(std::mt19937& rng) {
  std::normal_distribution<double> n01(0, 1);
  std::uniform_real_distribution<double> u01(0, 1);
  Start s;
  s.phi = kPi / 2 + kDeg * n01(rng);
  s.hip = kDeg * n01(rng);
  s.knee = kDeg * u01(rng);
  return s;
}

// The two-phase stand-up from lying (header): sit up, knees up, squat on the foot and buttocks
// (keyframes 0-2, time-switched, 3 s: every start ends in the same static squat, which erases the
// start's perturbation), then the searched rise (keyframes 3-6, switched by time or pitch) into
// the stand-up law with centre of mass feedback, switched on at knee <= crouch_knee_max.
Script two_phase_script(const RobotLegParams& p, const std::array<Keyframe, 4>& rise, double kp,
                        double kd, double up_rate, double up_kc, double knee_max) {
  Script c;
  c.keys = {{-90, 0, 1, -40, -1}, {-135, 90, 1, -40, -1}, {-150, 150, 1, -40, -1}};
  c.keys.insert(c.keys.end(), rise.begin(), rise.end());
  c.kp = kp;
  c.kd = kd;
  c.up_rate = up_rate;
  c.up_kc = up_kc;
  c.crouch_knee_max = knee_max;
  c.crouch_e_max = p.foot_length / 2 - 0.005;
  return c;
}

struct Tally {
  int ok = 0, n = 0;
  double t_stand_min = 1e9, t_stand_max = 0, t_up_max = 0, tau_hip = 0, tau_knee = 0;
};

// n starts from the scenario's distribution (seed), each with the rise keyframes' angles moved by
// N(0, kf_noise_deg).
Tally tally(const RobotLeg& leg, const Script& c, int n, unsigned seed, double kf_noise_deg) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0, 1);
  Tally t;
  for (int m = 0; m < n; ++m) {
    const Start s = draw_start(rng);
    Script d = c;
    for (std::size_t k = 3; k < d.keys.size() && kf_noise_deg > 0; ++k) {
      d.keys[k].hip_deg += kf_noise_deg * n01(rng);
      d.keys[k].knee_deg += kf_noise_deg * n01(rng);
    }
    const Outcome o = run_script(leg, d, 20.0, false, s.phi, s.knee, s.hip);
    ++t.n;
    if (o.t_stand > 0) {
      ++t.ok;
      t.t_stand_min = std::min(t.t_stand_min, o.t_stand);
      t.t_stand_max = std::max(t.t_stand_max, o.t_stand);
      t.t_up_max = std::max(t.t_up_max, o.t_first_up);
    }
    t.tau_hip = std::max(t.tau_hip, o.tau_hip_peak);
    t.tau_knee = std::max(t.tau_knee, o.tau_knee_peak);
  }
  return t;
}

void print_tally(const char* what, const Tally& t) {
  if (t.ok == 0) {
    std::printf("%s: 0 of %d stand, peak |tau| hip %.2f knee %.2f N m\n", what, t.n, t.tau_hip,
                t.tau_knee);
    return;
  }
  std::printf("%s: %d of %d stand (6 s at 0.9 L by %.2f-%.2f s, head first at 0.9 L by %.2f s), "
              "peak |tau| hip %.2f knee %.2f N m\n",
              what, t.ok, t.n, t.t_stand_min, t.t_stand_max, t.t_up_max, t.tau_hip, t.tau_knee);
}

}  // namespace

TEST_CASE("robot_leg: foot 0.10 m, +-4 N m: a scripted stand-up from lying, perturbed starts",
          "[robot_leg][standup]") {
  // Candidate defaults (header): the two-phase script stands from >= 16 of 20 starts of the
  // scenario's distribution. Its rise is a knife edge in the controller's own numbers (header):
  // printed, not asserted.
  RobotLegParams p;
  p.foot_length = 0.10;
  p.tau1_max = p.tau2_max = 4.0;
  const RobotLeg leg(p);
  const Script c = two_phase_script(
      p,
      {{{-149.66359810069861, 117.61382497636828, 0.058577412930445431, 130, 1},
        {-145.16944715224679, 63.033826059415944, 0.12271450324832495, 1.9603502727487292, -1},
        {-102.69157155334769, 24.781411571332871, 0.13107841918794347, 5.1241169234616679, -1},
        {-67.608948775813801, 8.5281820022869326, 0.10846246305446761, -22.702607761437783,
         -1}}},
      34.408612571656505, 0.21883511270990727, 0.93494002121387643, 2.6468905449456344,
      2.4647162577404176);
  const Tally t = tally(leg, c, 20, 12345, 0.0);
  print_tally("foot 0.10 m, 4 N m, 20 perturbed starts", t);
  CHECK(t.ok >= 16);
  CHECK(t.tau_hip <= 4.0);
  CHECK(t.tau_knee <= 4.0);
  print_tally("foot 0.10 m, 4 N m, + 0.5 deg on the rise keyframes", tally(leg, c, 10, 777, 0.5));
}

TEST_CASE("robot_leg: foot 0.14 m, +-5 N m: the stand-up from lying also survives keyframe noise",
          "[robot_leg][standup]") {
  RobotLegParams p;
  p.foot_length = 0.14;
  p.tau1_max = p.tau2_max = 5.0;
  const RobotLeg leg(p);
  const Script c = two_phase_script(
      p,
      {{{-149.39867995811909, 113.50644579100239, 0.060819495130143827, 129.8061573939321, 1},
        {-145.9961070038124, 80.165185456527027, 0.34362899986610645, 5.3433270661740488, -1},
        {-106.22847971272675, 42.087494095179217, 0.91436052067858276, -20.265362322808738, -1},
        {-100.7774596779773, 8.1691232504895872, 0.68711478959239991, -27.14152832767228, -1}}},
      20.298323979876479, 0.15417407375167208, 1.273568421931391, 5.821997605387768,
      2.2544569804054566);
  const Tally t = tally(leg, c, 20, 12345, 0.0);
  print_tally("foot 0.14 m, 5 N m, 20 perturbed starts", t);
  CHECK(t.ok >= 16);
  const Tally tn = tally(leg, c, 20, 777, 0.5);
  print_tally("foot 0.14 m, 5 N m, + 0.5 deg on the rise keyframes", tn);
  CHECK(tn.ok >= 10);
}
