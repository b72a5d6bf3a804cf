// The scripted grasp of the forestry crane (001 chapter 4): move over the log, align the yaw,
// open, descend, close, lift. It reads the crane plant's outputs by name (g_x.. l_phi, t1..t3)
// and knows no MuJoCo: the baseline row, and the proof that the contact model holds a log.
#include "plants/crane/grasp_policy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/config_error.hpp"

namespace rlx {
namespace {

constexpr double kPi = std::numbers::pi;

double wrap_pi(double a) { return std::remainder(a, 2.0 * kPi); }
// Into [-pi/2, pi/2]: the grapple and the log are symmetric under a half turn.
double fold_half(double a) { return std::remainder(a, kPi); }

}  // namespace

GraspPolicy::GraspPolicy(Env& env, bool close_early) : close_early_(close_early) {
  VarTable& v = env.vars();
  auto slot = [&](const std::string& name) -> const double* {
    const int i = v.find(name);
    if (i < 0)
      throw ConfigError("plant.type",
                        "the grasp policy needs the crane plant's variable '" + name + "'");
    return v.address(i);
  };
  gx_ = slot("g_x");
  gy_ = slot("g_y");
  gz_ = slot("g_z");
  gphi_ = slot("g_phi");
  lx_ = slot("l_x");
  ly_ = slot("l_y");
  lz_ = slot("l_z");
  lphi_ = slot("l_phi");
  d_ = slot("d");
  q8_ = slot("q8");
  t1_ = slot("t1");
  t2_ = slot("t2");
  t3_ = slot("t3");
  plate_ = slot("plate_depth");
  jaw_ratio_ = slot("jaw_ratio");
  const auto& in = env.plant().info().inputs;
  for (std::size_t k = 0; k < 6 && k < in.size(); ++k) umax_[k] = in[k].hi;
}

void GraspPolicy::act(const Env& env, Rng&, double* u) {
  if (env.steps() == 0) {
    phase_ = Phase::approach;
    risen_ = false;
    dwell_ = 0;
    timer_ = 0;
  }
  const double d = *d_, lz = *lz_;
  const double rg = std::hypot(*gx_, *gy_), rl = std::hypot(*lx_, *ly_);
  const double e_az = wrap_pi(std::atan2(*ly_, *lx_) - std::atan2(*gy_, *gx_));
  const double e_r = rl - rg;
  const double e_h = std::hypot(*lx_ - *gx_, *ly_ - *gy_);
  const double e_phi = fold_half(*lphi_ - *gphi_);
  // Wrist height targets: hovering with the open jaw tips 0.3 m above the log's top (open
  // tips hang about 0.75 m below the wrist, their hooks 0.8 m), and grasping with the upper
  // plate on the log. The episode starts with the closed tines 0.1 m above the log's top
  // (plant.params.start_over_log), so the approach first rises to the hover height and only
  // then slews and opens: a grapple swinging as the crane moves would knock the log.
  const double hover = lz + 0.5 * d + 1.05;
  // The jaw tips hang 0.857 cos(psi) below the wrist (psi = jaw_ratio (1 - q8), Table 4.2's
  // jaw length): the wrist stays high enough to keep them 5 cm off the ground, and comes down
  // onto the log as closing jaws swing their tips up.
  const double psi = *jaw_ratio_ * (1.0 - *q8_);
  const double tips_clear = 0.8566 * std::cos(psi) + 0.05;
  const double grasp = std::max(lz + 0.5 * d + *plate_ - 0.01, tips_clear);
  double z_target = hover, jaw = -1.0;
  ++timer_;
  switch (phase_) {
    case Phase::approach: {
      if (!risen_ && *gz_ > hover - 0.05) risen_ = true;
      jaw = close_early_ ? 1.0 : (risen_ ? -1.0 : 0.0);
      const bool ready = e_h < 0.04 && std::abs(e_phi) < 0.03 && std::abs(*gz_ - hover) < 0.1 &&
                         (close_early_ || *q8_ < 0.05);
      dwell_ = ready ? dwell_ + 1 : 0;
      if (dwell_ >= 10 || timer_ > 400) next(Phase::descend);
      break;
    }
    case Phase::descend:
      z_target = grasp;
      jaw = close_early_ ? 1.0 : -1.0;
      if (std::abs(*gz_ - grasp) < 0.02 || *t3_ > 0 || timer_ > 200) next(Phase::close);
      break;
    case Phase::close:
      z_target = grasp;
      jaw = 1.0;
      // Closed on the log (both jaws touch and have stopped), or fully closed on nothing.
      dwell_ = (*t1_ > 0 && *t2_ > 0) || *q8_ > 2.9 ? dwell_ + 1 : 0;
      if (dwell_ >= 20 || timer_ > 200) {
        z_lift_ = *gz_ + 0.6;
        next(Phase::lift);
      }
      break;
    case Phase::lift:
      z_target = z_lift_;
      jaw = 1.0;  // keep squeezing: the servo reference stays at the closed stop
      break;
  }
  // Decoupled proportional loops: slewing on the azimuth, telescope on the radius (about
  // 1.8 m of radius per m of q4 at this pose), boom on the height (dz/dq2 ~ the radius), the
  // rotator on the yaw (g_phi = q1 - q7, so u7 = u1 keeps it while slewing).
  const double u1 = 1.5 * e_az;
  u[0] = u1;
  u[1] = 1.0 * (z_target - *gz_) / std::max(rg, 1.0);
  u[2] = 0.0;
  u[3] = 1.0 * e_r / 1.8;
  u[4] = u1 - 2.0 * e_phi;
  u[5] = jaw * umax_[5];
  // Lifting: only the boom moves (chasing the held log's centre would drag it around); rising
  // to the hover height at the start, too.
  if (phase_ == Phase::lift || (phase_ == Phase::approach && !risen_)) u[0] = u[3] = u[4] = 0.0;
  for (int k = 0; k < 5; ++k) u[k] = std::clamp(u[k], -umax_[k], umax_[k]);
}

void GraspPolicy::next(Phase p) {
  phase_ = p;
  dwell_ = 0;
  timer_ = 0;
}

}  // namespace rlx
