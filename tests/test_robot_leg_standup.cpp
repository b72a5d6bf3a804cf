// Is the stand-up of the robot_leg plant (plants/robot_leg*, default RobotLegParams: 0.2/0.2/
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
// - Searched on the plant itself, the best (second test case below): crouch at 2.49 s, head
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
// The first test case asserts the robust half (stand-up law from three crouches); the second
// documents the best from-lying script, [!mayfail] because its numbers are chaotic.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "plants/robot_leg.hpp"

namespace {

using rlx::RobotLeg;
using rlx::RobotLegParams;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kDt = 0.01;

struct Keyframe {
  double hip_deg, knee_deg, duration_s;
};

// The scripted controller: open-loop keyframes tracked by a saturated PD law, switched by time,
// then (once the robot crouches on its flat foot) the stand-up law.
struct Script {
  std::vector<Keyframe> keys;
  double kp = 20, kd = 0.2;              // keyframe tracking [N m/rad], [N m s/rad]
  double up_rate = 0.3;                  // knee straightening rate of the stand-up [rad/s]
  double up_kp = 20, up_kd = 0.2;        // stand-up gains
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
      if (std::abs(wrapped) <= 0.15 && std::abs(e) <= 0.035 && knee <= 1.0 &&
          std::abs(at(l.dphi)) <= 1.5) {
        standing_up = true;
        knee_ref = knee;
        o.t_crouch = t;
      }
    }
    double tau_hip, tau_knee;
    if (standing_up) {
      knee_ref = std::max(0.0, knee_ref - c.up_rate * kDt);
      const double hip_ref = std::clamp(trunk_for_balance(knee_ref) - knee_ref, p.hip_min * kDeg,
                                        0.5);
      tau_hip = c.up_kp * (hip_ref - hip) - c.up_kd * at(l.dhip);
      tau_knee = c.up_kp * (knee_ref - knee) - c.up_kd * at(l.dknee);
    } else {
      while (key + 1 < c.keys.size() && t - t_key >= c.keys[key].duration_s) {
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

TEST_CASE("robot_leg: the best scripted stand-up from lying found (gets up, does not stay)",
          "[robot_leg][standup][!mayfail]") {
  // Documents the search's best plant-exact script from lying on the back at the default
  // parameters (header): it reaches the crouch at 2.49 s, the head passes 0.9 L (peak 0.653 m
  // = 1.004 L) but stays up only 0.33 s. The trajectory is chaotic: +-0.3 deg on a keyframe
  // or on the initial pitch drops the peak to about 0.3 m (sitting). Any change to the plant or
  // to MuJoCo changes these numbers, hence [!mayfail].
  const RobotLeg leg;
  const double length = leg.params().l1 + leg.params().l2 + leg.params().l3;
  Script c;
  c.keys = {{-81.59766931977147, 126.12768421290971, 0.66369244098887004},
            {-91.691866940863761, 91.648220967337508, 0.10970994520399206},
            {-150, 58.351602836365004, 0.77499852594281349},
            {21.116399430585837, 66.39215582820998, 0.74461253030282937},
            {-130.01871621836483, 31.141357973817168, 0.71454778258650775}};
  c.kp = 47.919598139631027;
  c.kd = 0.13551938019694379;
  const Outcome o = run_script(leg, c, 20.0, std::getenv("STANDUP_PRINT") != nullptr);
  std::printf("standup from lying (best found): crouch at %.2f s, head first at 0.9 L at %.2f s, "
              "longest upright %.2f s, peak head %.3f m (%.3f L), peak |tau| hip %.2f knee %.2f "
              "N m\n",
              o.t_crouch, o.t_first_up, o.up_longest, o.y_peak, o.y_peak / length, o.tau_hip_peak,
              o.tau_knee_peak);
  CHECK(o.y_peak >= 0.9 * length);
  CHECK(o.up_longest < 6.0);  // it falls: no stand-up from lying was found (header)
}
