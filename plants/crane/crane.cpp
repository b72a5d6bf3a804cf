#include "plants/crane/crane.hpp"

#include <fmt/format.h>
#include <mujoco/mujoco.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstring>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "core/sim/integrator.hpp"
#include "plants/mujoco/mujoco_runtime.hpp"

namespace rlx {
namespace {

constexpr double kPi = std::numbers::pi;

// The log's axis direction in the world at yaw phi (l_phi = 0: along +y, across the jaw plane
// at g_phi = 0; docs/plants.md).
Eigen::Vector3d log_axis(double phi) { return {-std::sin(phi), std::cos(phi), 0.0}; }

// An angle folded into [-pi/2, pi/2): the log is symmetric end for end.
double fold_half_turn(double a) { return a - kPi * std::floor(a / kPi + 0.5); }

}  // namespace

struct Crane::Workspace final : MujocoWorkspace {
  double diameter = -1.0;  // the log size m was last set to
};

std::unique_ptr<Plant> Crane::make(const OptionValues& values) {
  return std::make_unique<Crane>(schema().read(values, "plant.params"));
}

Crane::Crane(const CraneParams& p) : p_(p), info_(static_info()) {
  if (p_.contact_timeconst < 2.0 * p_.physics_dt)
    throw ConfigError("plant.params.contact_timeconst",
                      "must be at least 2 physics_dt (MuJoCo would stiffen it silently)");
  const double umax[6] = {p_.u1_max, p_.u2_max, p_.u3_max, p_.u4_max, p_.u7_max, p_.u8_max};
  for (int k = 0; k < 6; ++k) {
    info_.inputs[static_cast<std::size_t>(k)].lo = -umax[k];
    info_.inputs[static_cast<std::size_t>(k)].hi = umax[k];
  }
  install_mujoco_handlers();
  mjcf_ = crane::mjcf(p_);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "crane.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf_.size())) != 0)
    throw std::runtime_error("crane: MuJoCo VFS is full");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], mjcf_.data(), mjcf_.size());
  char error[1000] = "";
  {
    std::lock_guard<std::mutex> lock(mujoco_load_mutex());
    model_ = mj_loadXML(name, vfs.get(), error, sizeof error);
  }
  mj_deleteVFS(vfs.get());
  if (!model_) throw std::runtime_error(std::string("crane: MuJoCo rejected the model: ") + error);

  auto id = [&](int type, const std::string& n) {
    const int k = mj_name2id(model_, type, n.c_str());
    if (k < 0) throw std::logic_error("crane model has no " + n);
    return k;
  };
  const char* joints[10] = {"q1", "q2", "q3", "q4", "q5", "q6", "q7", "jaw1", "q4b", "jaw2"};
  for (int k = 0; k < 10; ++k) {
    const int j = id(mjOBJ_JOINT, joints[k]);
    qadr_[static_cast<std::size_t>(k)] = model_->jnt_qposadr[j];
    vadr_[static_cast<std::size_t>(k)] = model_->jnt_dofadr[j];
  }
  const int lj = id(mjOBJ_JOINT, "log");
  log_qadr_ = model_->jnt_qposadr[lj];
  log_vadr_ = model_->jnt_dofadr[lj];
  log_body_ = id(mjOBJ_BODY, "log");
  log_geom_ = id(mjOBJ_GEOM, "log");
  if (p_.supports)
    for (int k = 0; k < 2; ++k)
      support_mocap_[k] = model_->body_mocapid[id(mjOBJ_BODY, "support" + std::to_string(k + 1))];
  for (int k = 0; k < 12; ++k)
    frame_body_[static_cast<std::size_t>(k)] = id(mjOBJ_BODY, "f" + std::to_string(k + 1));
  if (model_->nv != 16 || model_->nq != 17 || model_->na != 6 || model_->nu != 6)
    throw std::logic_error("crane model: unexpected number of degrees of freedom");
  part_of_geom_.assign(static_cast<std::size_t>(model_->ngeom), 0);
  for (int g = 0; g < model_->ngeom; ++g) {
    const std::string n =
        mj_id2name(model_, mjOBJ_GEOM, g) ? mj_id2name(model_, mjOBJ_GEOM, g) : "";
    int part = 0;
    if (n.rfind("jaw1", 0) == 0) part = 1;
    if (n.rfind("jaw2", 0) == 0) part = 2;
    if (n == "plate") part = 3;
    if (n == "log") part = 4;
    part_of_geom_[static_cast<std::size_t>(g)] = part;
  }
}

Crane::~Crane() {
  if (model_) mj_deleteModel(model_);
}

void Crane::rhs(double, const double*, const double*, double*) const {
  throw std::logic_error("plant 'crane' is a MuJoCo simulation: use integrator 'discrete'");
}

std::unique_ptr<PlantWorkspace> Crane::make_workspace() const {
  auto w = std::make_unique<Workspace>();
  w->m = mj_copyModel(nullptr, model_);
  w->d = mj_makeData(w->m);
  return w;
}

Crane::Workspace& Crane::workspace(PlantWorkspace* ws, std::unique_ptr<PlantWorkspace>& tmp) const {
  if (!ws) {
    tmp = make_workspace();
    ws = tmp.get();
  }
  auto* w = dynamic_cast<Workspace*>(ws);
  if (!w) throw std::logic_error("crane: workspace of another plant");
  return *w;
}

// Writes x into the workspace: the log's size and mass for this d (then MuJoCo's derived
// constants, once per new diameter), the support bars under the initial log pose, and the
// simulator state.
void Crane::load(Workspace& w, const double* x) const {
  mjModel* m = w.m;
  mjData* d = w.d;
  const double dia = x[kD];
  if (!(dia > 0.0 && dia <= 1.0))
    throw IntegrationError("crane: log diameter d must be in (0, 1] m");
  if (dia != w.diameter) {
    const double r = 0.5 * dia, len = p_.log_length, mass = p_.log_density * kPi * r * r * len;
    m->geom_size[3 * log_geom_] = r;
    m->geom_size[3 * log_geom_ + 1] = 0.5 * len - r;
    m->geom_rbound[log_geom_] = 0.5 * len;
    m->geom_friction[3 * log_geom_ + 2] = p_.rolling_resistance * r;  // MuJoCo's unit: m
    m->body_mass[log_body_] = mass;
    const double across = mass * (3.0 * r * r + len * len) / 12.0, along = 0.5 * mass * r * r;
    m->body_inertia[3 * log_body_] = across;  // the log lies along its local y
    m->body_inertia[3 * log_body_ + 1] = along;
    m->body_inertia[3 * log_body_ + 2] = across;
    mj_setConst(m, d);
    w.diameter = dia;
  }
  for (int k = 0; k < 10; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const bool jaw = k == 7 || k == 9;
    d->qpos[qadr_[kk]] = jaw ? p_.jaw_ratio * (x[k] - 1.0) : x[k];
    d->qvel[vadr_[kk]] = jaw ? p_.jaw_ratio * x[kDq1 + k] : x[kDq1 + k];
  }
  for (int k = 0; k < 7; ++k) d->qpos[log_qadr_ + k] = x[kLogPos + k];
  for (int k = 0; k < 6; ++k) d->qvel[log_vadr_ + k] = x[kLogVel + k];
  for (int k = 0; k < 16; ++k) d->qacc_warmstart[k] = x[kWarm + k];
  for (int k = 0; k < 6; ++k) d->act[k] = k == 5 ? p_.jaw_ratio * (x[kRef + k] - 1.0) : x[kRef + k];
  if (p_.supports) {
    const double phi = x[kLphi0];
    const Eigen::Vector3d c(x[kLr0] * std::sin(x[kLtheta0]), x[kLr0] * std::cos(x[kLtheta0]), 0.0);
    const Eigen::Vector3d axis = log_axis(phi);
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d s = c + (k == 0 ? -0.5 : 0.5) * p_.support_spacing * axis;
      double* pos = d->mocap_pos + 3 * support_mocap_[k];
      pos[0] = s.x();
      pos[1] = s.y();
      pos[2] = p_.support_height - 0.1;  // the bar is 0.2 m tall
      double* q = d->mocap_quat + 4 * support_mocap_[k];
      q[0] = std::cos(0.5 * phi);
      q[1] = q[2] = 0.0;
      q[3] = std::sin(0.5 * phi);
    }
  }
  d->time = 0.0;
  for (int k = 0; k < mjNWARNING; ++k) d->warning[k].number = 0;
}

void Crane::store(const Workspace& w, const double* x, double* x_next) const {
  const mjData* d = w.d;
  for (int k = 0; k < 10; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const bool jaw = k == 7 || k == 9;
    x_next[k] = jaw ? 1.0 + d->qpos[qadr_[kk]] / p_.jaw_ratio : d->qpos[qadr_[kk]];
    x_next[kDq1 + k] = jaw ? d->qvel[vadr_[kk]] / p_.jaw_ratio : d->qvel[vadr_[kk]];
  }
  for (int k = 0; k < 7; ++k) x_next[kLogPos + k] = d->qpos[log_qadr_ + k];
  for (int k = 0; k < 6; ++k) x_next[kLogVel + k] = d->qvel[log_vadr_ + k];
  for (int k = 0; k < 16; ++k) x_next[kWarm + k] = d->qacc_warmstart[k];
  for (int k = 0; k < 6; ++k)
    x_next[kRef + k] = k == 5 ? 1.0 + d->act[k] / p_.jaw_ratio : d->act[k];
  for (int k = kD; k < kNumStates; ++k) x_next[k] = x[k];
}

void Crane::discrete_step(const double* x, const double* u, double dt, double* x_next) const {
  discrete_step_with(nullptr, x, u, dt, x_next);
}

void Crane::discrete_step_with(PlantWorkspace* ws, const double* x, const double* u, double dt,
                               double* x_next) const {
  std::unique_ptr<PlantWorkspace> tmp;
  Workspace& w = workspace(ws, tmp);
  load(w, x);
  const long n = std::max(1L, std::lround(dt / p_.physics_dt));
  w.m->opt.timestep = dt / static_cast<double>(n);  // exactly n steps per control period
  for (int k = 0; k < 6; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const double v = clip(u[k], info_.inputs[kk].lo, info_.inputs[kk].hi);
    w.d->ctrl[k] = k == 5 ? p_.jaw_ratio * v : v;
  }
  for (long s = 0; s < n; ++s) {
    mj_step(w.m, w.d);
    // MuJoCo resets the data silently after a bad acceleration; that is a failed step here.
    if (w.d->warning[mjWARN_BADQACC].number > 0)
      throw IntegrationError("crane: MuJoCo met a non-finite or huge acceleration");
  }
  store(w, x, x_next);
}

void Crane::complete_state(double* x) const {
  if (x[kD] == 0.0) x[kD] = p_.log_diameter;
  // The same pose, within Table 4.1's range (+-3.71 rad covers the full turn).
  if (p_.q1_from_log) x[0] = std::remainder(kPi / 2 - x[kLtheta0] + x[0], 2.0 * kPi);
  x[kQ4b] = x[3];
  x[kQ8b] = x[7];
  x[kDq1 + 8] = x[kDq1 + 3];
  x[kDq1 + 9] = x[kDq1 + 7];
  const double rest = (p_.supports ? p_.support_height : 0.0) + 0.5 * x[kD];
  if (p_.start_over_log) {
    std::array<double, 8> q;
    for (std::size_t k = 0; k < 8; ++k) q[k] = x[k];
    const double tip_z = rest + 0.5 * x[kD] + p_.start_clearance + p_.jaw_radius - p_.base_height;
    bool solved = crane::solve_start(x[kLr0], tip_z, q);
    if (!solved) {
      // A telescope or tilt far from Table 4.4's (q4 = 0.25 m, q6 = pi/2) can put the log out
      // of reach of q2, q3 alone: the start then takes Table 4.4's q4 and q6 as well.
      q[3] = 0.25;
      q[5] = kPi / 2;
      solved = crane::solve_start(x[kLr0], tip_z, q);
      if (solved) {
        x[3] = x[kQ4b] = q[3];
        x[5] = q[5];
      }
    }
    if (!solved)
      throw ConfigError("plant.params.start_over_log",
                        fmt::format("no pose of q2, q3 puts the grapple over a log at l_r0 = {} m "
                                    "(d = {} m, start_clearance {} m)",
                                    x[kLr0], x[kD], p_.start_clearance));
    x[1] = q[1];
    x[2] = q[2];
    x[4] = q[4];
  }
  const int joint_of_ref[6] = {0, 1, 2, 3, 6, 7};
  for (int k = 0; k < 6; ++k) x[kRef + k] = x[joint_of_ref[k]];
  x[kLogPos] = x[kLr0] * std::sin(x[kLtheta0]);
  x[kLogPos + 1] = x[kLr0] * std::cos(x[kLtheta0]);
  x[kLogPos + 2] = rest;
  x[kLogPos + 3] = std::cos(0.5 * x[kLphi0]);
  x[kLogPos + 4] = 0.0;
  x[kLogPos + 5] = 0.0;
  x[kLogPos + 6] = std::sin(0.5 * x[kLphi0]);
}

void Crane::outputs(PlantWorkspace* ws, const double* x, double* y) const {
  std::unique_ptr<PlantWorkspace> tmp;
  Workspace& w = workspace(ws, tmp);
  load(w, x);
  mjModel* m = w.m;
  mjData* d = w.d;
  mj_kinematics(m, d);
  mj_collision(m, d);
  double touch[4] = {0, 0, 0, 0};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const int a = part_of_geom_[static_cast<std::size_t>(con.geom1)];
    const int b = part_of_geom_[static_cast<std::size_t>(con.geom2)];
    if (con.dist > p_.contact_tol) continue;
    if (a == 4 && b >= 1 && b <= 3) touch[b] = 1.0;
    if (b == 4 && a >= 1 && a <= 3) touch[a] = 1.0;
  }
  y[kT1] = touch[1];
  y[kT2] = touch[2];
  y[kT3] = touch[3];
  const double* g = d->xpos + 3 * frame_body_[7];
  y[kGx] = g[0];
  y[kGy] = g[1];
  y[kGz] = g[2];
  y[kGphi] = x[0] - x[6];
  const double* l = x + kLogPos;
  y[kLx] = l[0];
  y[kLy] = l[1];
  y[kLz] = l[2];
  y[kLr] = std::hypot(l[0], l[1]);
  y[kLtheta] = std::atan2(l[0], l[1]);
  // The log's axis is its local y: R e_y from the quaternion (w, x, y, z).
  const double qw = l[3], qx = l[4], qy = l[5], qz = l[6];
  const double ax = 2.0 * (qx * qy - qw * qz), ay = 1.0 - 2.0 * (qx * qx + qz * qz);
  y[kLphi] = fold_half_turn(std::atan2(-ax, ay));
  y[kLz0] = (p_.supports ? p_.support_height : 0.0) + 0.5 * x[kD];
  // Lowest point of the colliding geoms (capsules: the lower end's sphere; boxes: corners).
  double zmin = kInf;
  for (int gi = 0; gi < m->ngeom; ++gi) {
    if (m->geom_contype[gi] == 0 || m->geom_bodyid[gi] == 0 ||
        m->body_mocapid[m->geom_bodyid[gi]] >= 0)
      continue;
    const double* p = d->geom_xpos + 3 * gi;
    const double* r = d->geom_xmat + 9 * gi;  // row-major: column k is local axis k
    const double* s = m->geom_size + 3 * gi;
    double z = p[2];
    if (m->geom_type[gi] == mjGEOM_CAPSULE) {
      z -= std::abs(r[8]) * s[1] + s[0];
    } else if (m->geom_type[gi] == mjGEOM_BOX) {
      z -= std::abs(r[6]) * s[0] + std::abs(r[7]) * s[1] + std::abs(r[8]) * s[2];
    }
    zmin = std::min(zmin, z);
  }
  y[kZmin] = zmin;
}

std::array<Eigen::Isometry3d, 12> Crane::frames(const double* x) const {
  std::unique_ptr<PlantWorkspace> tmp;
  Workspace& w = workspace(nullptr, tmp);
  load(w, x);
  mj_kinematics(w.m, w.d);
  std::array<Eigen::Isometry3d, 12> out;
  for (std::size_t k = 0; k < 12; ++k) {
    const int b = frame_body_[k];
    Eigen::Isometry3d h = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = w.d->xmat[9 * b + 3 * i + j];
    h.linear() = r;
    h.translation() = Eigen::Vector3d(w.d->xpos[3 * b], w.d->xpos[3 * b + 1],
                                      w.d->xpos[3 * b + 2] - p_.base_height);
    out[k] = h;
  }
  return out;
}

}  // namespace rlx
