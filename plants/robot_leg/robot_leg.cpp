#include "plants/robot_leg/robot_leg.hpp"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "core/config_error.hpp"
#include "core/sim/integrator.hpp"
#include "plants/mujoco/mujoco_runtime.hpp"

namespace rlx {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

struct RobotLeg::Workspace final : MujocoWorkspace {};

std::unique_ptr<Plant> RobotLeg::make(const OptionValues& values) {
  return std::make_unique<RobotLeg>(schema().read(values, "plant.params"));
}

RobotLeg::RobotLeg(const RobotLegParams& p) : p_(p), info_(static_info()) {
  if (p_.contact_timeconst < 2.0 * p_.physics_dt)
    throw ConfigError("plant.params.contact_timeconst",
                      "must be at least 2 physics_dt (MuJoCo would stiffen it silently)");
  if (p_.knee_min >= p_.knee_max)
    throw ConfigError("plant.params.knee_min", "must be below knee_max");
  if (p_.l1 <= p_.foot_thickness + p_.link_radius)
    throw ConfigError("plant.params.l1", "must exceed foot_thickness + link_radius");
  if (p_.l3 <= p_.link_radius) throw ConfigError("plant.params.l3", "must exceed link_radius");
  const double deg = kPi / 180.0;
  info_.states[3].lo = p_.knee_min * deg;
  info_.states[3].hi = p_.knee_max * deg;
  info_.states[4].lo = p_.hip_min * deg;
  info_.states[4].hi = p_.hip_max * deg;
  info_.inputs[0].lo = -p_.tau1_max;
  info_.inputs[0].hi = p_.tau1_max;
  info_.inputs[1].lo = -p_.tau2_max;
  info_.inputs[1].hi = p_.tau2_max;
  if (p_.hip_locked) {
    // No hip joint: its position, velocity and warm-start entry and its motor go.
    auto drop = [this](const std::string& name) {
      auto& s = info_.states;
      s.erase(std::remove_if(s.begin(), s.end(), [&](const Quantity& q) { return q.name == name; }),
              s.end());
    };
    for (const char* n : {"hip", "dhip", "warm4"}) drop(n);
    info_.inputs.erase(info_.inputs.begin());
    lay_ = Layout{0, 1, 2, 3, -1, 4, 5, 6, 7, -1, 8, 12, 13, 4, 4, 14};
  }

  install_mujoco_handlers();
  mjcf_ = robot_leg::mjcf(p_);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "robot_leg.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf_.size())) != 0)
    throw std::runtime_error("robot_leg: MuJoCo VFS is full");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], mjcf_.data(), mjcf_.size());
  char error[1000] = "";
  {
    std::lock_guard<std::mutex> lock(mujoco_load_mutex());
    model_ = mj_loadXML(name, vfs.get(), error, sizeof error);
  }
  mj_deleteVFS(vfs.get());
  if (!model_)
    throw std::runtime_error(std::string("robot_leg: MuJoCo rejected the model: ") + error);
  if (model_->nq != lay_.nq || model_->nv != lay_.nv || model_->nu != n_inputs() ||
      model_->na != 0) {
    mj_deleteModel(model_);
    model_ = nullptr;
    throw std::logic_error("robot_leg model: unexpected number of degrees of freedom");
  }
  const char* geoms[4] = {"foot", "shank", "thigh", "trunk"};
  for (int k = 0; k < 4; ++k) geom_[k] = mj_name2id(model_, mjOBJ_GEOM, geoms[k]);
  head_site_ = mj_name2id(model_, mjOBJ_SITE, "head");
}

RobotLeg::~RobotLeg() {
  if (model_) mj_deleteModel(model_);
}

void RobotLeg::rhs(double, const double*, const double*, double*) const {
  throw std::logic_error("plant 'robot_leg' is a MuJoCo simulation: use integrator 'discrete'");
}

std::unique_ptr<PlantWorkspace> RobotLeg::make_workspace() const {
  auto w = std::make_unique<Workspace>();
  w->m = mj_copyModel(nullptr, model_);
  w->d = mj_makeData(w->m);
  return w;
}

RobotLeg::Workspace& RobotLeg::workspace(PlantWorkspace* ws,
                                         std::unique_ptr<PlantWorkspace>& tmp) const {
  if (!ws) {
    tmp = make_workspace();
    ws = tmp.get();
  }
  auto* w = dynamic_cast<Workspace*>(ws);
  if (!w) throw std::logic_error("robot_leg: workspace of another plant");
  return *w;
}

// Writes the simulator state of x into the workspace; nothing of a previous call remains.
void RobotLeg::load(Workspace& w, const double* x) const {
  mjData* d = w.d;
  for (int k = 0; k < lay_.nq; ++k) d->qpos[k] = x[k];
  for (int k = 0; k < lay_.nv; ++k) {
    d->qvel[k] = x[lay_.dx + k];
    d->qacc_warmstart[k] = x[lay_.warm + k];
  }
  d->time = 0.0;
  for (int k = 0; k < mjNWARNING; ++k) d->warning[k].number = 0;
}

// From the workspace's kinematics (mj_kinematics done).
RobotLeg::Geometry RobotLeg::geometry_at(const Workspace& w) const {
  const mjModel* m = w.m;
  const mjData* d = w.d;
  Geometry out;
  int n = 0;
  for (int k = 0; k < 4; ++k) {
    const int g = geom_[k];
    const double* c = d->geom_xpos + 3 * g;
    const double* r = d->geom_xmat + 9 * g;  // row-major: column j is the geom's local axis j
    const double* s = m->geom_size + 3 * g;
    if (k == 0) {  // the plate's corners in the x-z plane (its local x and z axes)
      for (double a : {-1.0, 1.0})
        for (double b : {-1.0, 1.0}) {
          out.cx[n] = c[0] + a * r[0] * s[0] + b * r[2] * s[2];
          out.cz[n] = c[2] + a * r[6] * s[0] + b * r[8] * s[2];
          out.radius[n] = 0.0;
          ++n;
        }
    } else {  // the capsule's end caps (its local z axis, half-length s[1], radius s[0])
      for (double a : {-1.0, 1.0}) {
        out.cx[n] = c[0] + a * r[2] * s[1];
        out.cz[n] = c[2] + a * r[8] * s[1];
        out.radius[n] = s[0];
        ++n;
      }
    }
  }
  double mass = 0, mx = 0, mz = 0;
  for (int b = 1; b < m->nbody; ++b) {
    mass += m->body_mass[b];
    mx += m->body_mass[b] * d->xipos[3 * b];
    mz += m->body_mass[b] * d->xipos[3 * b + 2];
  }
  out.x_com = mx / mass;
  out.y_com = mz / mass;
  return out;
}

RobotLeg::Support RobotLeg::support_of(const Geometry& g, double tol) {
  Support out;
  out.z_min = kInf;
  for (int k = 0; k < Geometry::kFeatures; ++k)
    out.z_min = std::min(out.z_min, g.cz[k] - g.radius[k]);
  out.x_lo = kInf;
  out.x_hi = -kInf;
  for (int k = 0; k < Geometry::kFeatures; ++k)
    if (g.cz[k] - g.radius[k] <= out.z_min + tol) {
      out.x_lo = std::min(out.x_lo, g.cx[k]);
      out.x_hi = std::max(out.x_hi, g.cx[k]);
    }
  out.x_com = g.x_com;
  out.y_com = g.y_com;
  return out;
}

RobotLeg::Geometry RobotLeg::geometry(PlantWorkspace* ws, const double* x) const {
  std::unique_ptr<PlantWorkspace> tmp;
  Workspace& w = workspace(ws, tmp);
  load(w, x);
  mj_kinematics(w.m, w.d);
  return geometry_at(w);
}

void RobotLeg::discrete_step(const double* x, const double* u, double dt, double* x_next) const {
  discrete_step_with(nullptr, x, u, dt, x_next);
}

void RobotLeg::discrete_step_with(PlantWorkspace* ws, const double* x, const double* u, double dt,
                                  double* x_next) const {
  std::unique_ptr<PlantWorkspace> tmp;
  Workspace& w = workspace(ws, tmp);
  load(w, x);
  const long n = std::max(1L, std::lround(dt / p_.physics_dt));
  w.m->opt.timestep = dt / static_cast<double>(n);  // exactly n steps per control period
  for (int k = 0; k < n_inputs(); ++k) {
    const auto kk = static_cast<std::size_t>(k);
    w.d->ctrl[k] = clip(u[k], info_.inputs[kk].lo, info_.inputs[kk].hi);
  }
  for (long s = 0; s < n; ++s) {
    mj_step(w.m, w.d);
    // MuJoCo resets the data silently after a bad acceleration; that is a failed step here.
    if (w.d->warning[mjWARN_BADQACC].number > 0)
      throw IntegrationError("robot_leg: MuJoCo met a non-finite or huge acceleration");
  }
  const mjData* d = w.d;
  for (int k = 0; k < lay_.nq; ++k) x_next[k] = d->qpos[k];
  for (int k = 0; k < lay_.nv; ++k) {
    x_next[lay_.dx + k] = d->qvel[k];
    x_next[lay_.warm + k] = d->qacc_warmstart[k];
  }
  // The monitors at the new state (mj_step leaves the kinematics of the state before its last
  // substep).
  mj_kinematics(w.m, w.d);
  const double y = d->site_xpos[3 * head_site_ + 2];
  const double length = p_.l1 + p_.l2 + p_.l3;
  x_next[lay_.t_up] = y >= p_.upright_height * length ? x[lay_.t_up] + dt : 0.0;
  x_next[lay_.y_peak] = std::max(x[lay_.y_peak], y);
}

void RobotLeg::complete_state(double* x) const {
  for (int k = 0; k < lay_.nv; ++k) x[lay_.warm + k] = 0.0;
  std::unique_ptr<PlantWorkspace> tmp;
  Workspace& w = workspace(nullptr, tmp);
  load(w, x);
  mj_kinematics(w.m, w.d);
  const Support s = support_of(geometry_at(w), 0.0);
  x[lay_.z] -= s.z_min;
  // The head height at the corrected z: the whole body moved by -z_min.
  const double y = w.d->site_xpos[3 * head_site_ + 2] - s.z_min;
  x[lay_.y_peak] = std::max(x[lay_.y_peak], y);
}

void RobotLeg::outputs(PlantWorkspace* ws, const double* x, double* y) const {
  std::unique_ptr<PlantWorkspace> tmp;
  Workspace& w = workspace(ws, tmp);
  load(w, x);
  mj_kinematics(w.m, w.d);
  const mjData* d = w.d;
  y[kTheta0] = x[lay_.phi];
  y[kTheta1] = p_.hip_locked ? 0.0 : x[lay_.hip];
  y[kTheta2] = x[lay_.knee];
  y[kDtheta0] = x[lay_.dphi];
  y[kDtheta1] = p_.hip_locked ? 0.0 : x[lay_.dhip];
  y[kDtheta2] = x[lay_.dknee];
  const Support s = support_of(geometry_at(w), p_.contact_tol);
  y[kThetaM] = std::atan2(s.x_com - x[lay_.x], s.y_com - x[lay_.z]);
  y[kY] = d->site_xpos[3 * head_site_ + 2];
  y[kL] = p_.l1 + p_.l2 + p_.l3;
  y[kXCom] = s.x_com;
  y[kYCom] = s.y_com;
  // Each part's lowest point against the floor (capsules: the lower end's cap; the plate: its
  // lowest corner).
  for (int k = 0; k < 4; ++k) {
    const int g = geom_[k];
    const double* r = d->geom_xmat + 9 * g;
    const double* sz = w.m->geom_size + 3 * g;
    const double lowest =
        k == 0 ? d->geom_xpos[3 * g + 2] - std::abs(r[6]) * sz[0] - std::abs(r[8]) * sz[2]
               : d->geom_xpos[3 * g + 2] - std::abs(r[8]) * sz[1] - sz[0];
    y[kCFoot + k] = lowest <= p_.contact_tol ? 1.0 : 0.0;
  }
}

}  // namespace rlx
