#include "plants/mujoco/mujoco_plant.hpp"

#include <fmt/format.h>
#include <mujoco/mujoco.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "core/config/names.hpp"
#include "core/config_error.hpp"
#include "core/sim/integrator.hpp"
#include "plants/mujoco/mujoco_runtime.hpp"

namespace rlx {
namespace {

// A MuJoCo name as a name formulas can use: characters other than letters, digits and '_'
// become '_', a leading digit gets a '_' in front; unnamed objects are <kind><index>.
std::string usable_name(const mjModel* m, int type, int id, const char* kind) {
  const char* n = mj_id2name(m, type, id);
  std::string s = n && *n ? n : fmt::format("{}{}", kind, id);
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) c = '_';
  if (std::isdigit(static_cast<unsigned char>(s[0]))) s.insert(s.begin(), '_');
  return s;
}

std::string sensor_unit(int type) {
  switch (type) {
    case mjSENS_TOUCH:
    case mjSENS_FORCE:
      return "N";
    case mjSENS_TORQUE:
    case mjSENS_SUBTREEANGMOM:
      return type == mjSENS_TORQUE ? "N m" : "kg m^2/s";
    case mjSENS_ACCELEROMETER:
    case mjSENS_FRAMELINACC:
      return "m/s^2";
    case mjSENS_VELOCIMETER:
    case mjSENS_FRAMELINVEL:
    case mjSENS_SUBTREELINVEL:
      return "m/s";
    case mjSENS_GYRO:
    case mjSENS_FRAMEANGVEL:
    case mjSENS_BALLANGVEL:
      return "rad/s";
    case mjSENS_FRAMEANGACC:
      return "rad/s^2";
    case mjSENS_RANGEFINDER:
    case mjSENS_FRAMEPOS:
    case mjSENS_SUBTREECOM:
      return "m";
    default:
      return "-";  // joint, tendon and actuator sensors: the unit of what they measure
  }
}

}  // namespace

struct MujocoPlant::Workspace final : MujocoWorkspace {};

MujocoPlant::MujocoPlant(const MujocoPlantSpec& spec) : spec_(spec) {
  install_mujoco_handlers();
  if (spec_.model.empty())
    throw ConfigError("plant.model", "missing; expected the MJCF file, e.g. model: cartpole.xml");
  char error[1000] = "";
  {
    std::lock_guard<std::mutex> lock(mujoco_load_mutex());
    try {
      model_ = mj_loadXML(spec_.model.c_str(), nullptr, error, sizeof error);
    } catch (const std::runtime_error& e) {
      throw ConfigError("plant.model",
                        fmt::format("MuJoCo could not load '{}': {}", spec_.model, e.what()));
    }
  }
  if (!model_) {
    std::string msg = error;  // MuJoCo's own words, without the line break it ends with
    while (!msg.empty() && std::isspace(static_cast<unsigned char>(msg.back()))) msg.pop_back();
    throw ConfigError("plant.model", fmt::format("MuJoCo could not load '{}': {}", spec_.model,
                                                 msg.empty() ? "no model (and no message)" : msg));
  }
  // A model MuJoCo loaded but this plant refuses (a ConfigError below) is freed here: the
  // destructor does not run for a constructor that throws.
  struct FreeOnThrow {
    mjModel*& model;
    bool armed = true;
    ~FreeOnThrow() {
      if (armed && model) {
        mj_deleteModel(model);
        model = nullptr;
      }
    }
  } free_on_throw{model_};
  const mjModel* m = model_;
  nq_ = m->nq;
  nv_ = m->nv;
  na_ = m->na;
  nu_ = m->nu;
  for (int s = 0; s < m->nsensor; ++s) {
    if (m->sensor_type[s] == mjSENS_CLOCK || m->sensor_type[s] == mjSENS_USER)
      throw ConfigError("plant.model",
                        fmt::format("'{}': sensor '{}' is a {} sensor, which rlx cannot evaluate "
                                    "(time is the env's t); expected other sensors",
                                    spec_.model, usable_name(m, mjOBJ_SENSOR, s, "sensor"),
                                    m->sensor_type[s] == mjSENS_CLOCK ? "clock" : "user"));
    if (m->sensor_needstage[s] == mjSTAGE_ACC) ctrl_in_state_ = true;
  }
  sensor_values_ = m->nsensordata;

  PlantInfo& i = info_;
  i.name = kType;
  i.summary = "MuJoCo model " + spec_.model;
  i.equation = fmt::format(
      "MJCF {} stepped by MuJoCo {} ({} integrator, timestep {} s): nq {}, nv {}, na {}, nu {}, "
      "{} sensor values",
      spec_.model, mj_versionString(),
      m->opt.integrator == mjINT_RK4 ? "RK4"
                                     : (m->opt.integrator == mjINT_IMPLICIT ? "implicit" : "Euler"),
      m->opt.timestep, nq_, nv_, na_, nu_, sensor_values_);
  i.assumptions =
      "A discrete map: each control period dt runs n = round(dt / timestep) MuJoCo steps of "
      "dt / n with the input held. The state is the simulator state (qpos, qvel, act, "
      "qacc_warmstart" +
      std::string(ctrl_in_state_ ? ", the last controls" : "") +
      "), so a run resumes bit for bit. Inputs are clipped to ctrlrange where ctrllimited. "
      "Outputs are evaluated by mj_forward at the state" +
      std::string(ctrl_in_state_ ? " with the last controls" : "") + ".";
  i.default_integrator = "discrete";
  i.default_substeps = 1;
  i.default_dt = 0.02;
  i.discrete = true;

  // States: qpos, then qvel, named after the joints.
  std::vector<std::string> pos(static_cast<std::size_t>(nq_)), vel(static_cast<std::size_t>(nv_));
  std::vector<std::string> pos_unit(pos.size(), "-"), vel_unit(vel.size(), "-");
  std::vector<std::string> pos_doc(pos.size()), vel_doc(vel.size());
  for (int j = 0; j < m->njnt; ++j) {
    const std::string n = usable_name(m, mjOBJ_JOINT, j, "joint");
    const int qa = m->jnt_qposadr[j], va = m->jnt_dofadr[j];
    auto set_pos = [&](int k, const std::string& name, const char* unit, const std::string& doc) {
      pos[static_cast<std::size_t>(qa + k)] = name;
      pos_unit[static_cast<std::size_t>(qa + k)] = unit;
      pos_doc[static_cast<std::size_t>(qa + k)] = doc;
    };
    auto set_vel = [&](int k, const std::string& name, const char* unit, const std::string& doc) {
      vel[static_cast<std::size_t>(va + k)] = name;
      vel_unit[static_cast<std::size_t>(va + k)] = unit;
      vel_doc[static_cast<std::size_t>(va + k)] = doc;
    };
    switch (m->jnt_type[j]) {
      case mjJNT_HINGE:
        set_pos(0, n, "rad", "hinge joint angle (qpos)");
        set_vel(0, "d" + n, "rad/s", "hinge joint velocity (qvel)");
        break;
      case mjJNT_SLIDE:
        set_pos(0, n, "m", "slide joint position (qpos)");
        set_vel(0, "d" + n, "m/s", "slide joint velocity (qvel)");
        break;
      case mjJNT_BALL:
        for (int k = 0; k < 4; ++k)
          set_pos(k, n + "_q" + "wxyz"[k], "-", "ball joint quaternion (qpos)");
        for (int k = 0; k < 3; ++k)
          set_vel(k, "d" + n + "_w" + "xyz"[k], "rad/s",
                  "ball joint angular velocity, local frame (qvel)");
        quats_.push_back({qa, false});
        break;
      default:  // free
        for (int k = 0; k < 3; ++k)
          set_pos(k, n + "_" + "xyz"[k], "m", "free joint position, world (qpos)");
        for (int k = 0; k < 4; ++k)
          set_pos(3 + k, n + "_q" + "wxyz"[k], "-", "free joint quaternion (qpos)");
        for (int k = 0; k < 3; ++k)
          set_vel(k, "d" + n + "_v" + "xyz"[k], "m/s", "free joint linear velocity, world (qvel)");
        for (int k = 0; k < 3; ++k)
          set_vel(3 + k, "d" + n + "_w" + "xyz"[k], "rad/s",
                  "free joint angular velocity, local frame (qvel)");
        quats_.push_back({qa, true});
    }
  }
  for (std::size_t k = 0; k < pos.size(); ++k)
    i.states.push_back({pos[k], pos_unit[k], pos_doc[k]});
  for (std::size_t k = 0; k < vel.size(); ++k)
    i.states.push_back({vel[k], vel_unit[k], vel_doc[k]});
  std::vector<std::string> actuator(static_cast<std::size_t>(nu_));
  for (int a = 0; a < nu_; ++a)
    actuator[static_cast<std::size_t>(a)] = usable_name(m, mjOBJ_ACTUATOR, a, "actuator");
  for (int a = 0; a < na_; ++a) {
    // The activations belong to the last na actuators (those with dynamics).
    const std::string& owner = actuator[static_cast<std::size_t>(nu_ - na_ + a)];
    i.states.push_back({"act_" + owner, "-", "activation of actuator " + owner + " (MuJoCo act)"});
  }
  for (std::size_t k = 0; k < vel.size(); ++k)
    i.states.push_back({"warm_" + vel[k], "-",
                        "MuJoCo solver warm start (qacc_warmstart) of " + vel[k] +
                            ", kept so a resumed run continues bit for bit"});
  if (ctrl_in_state_)
    for (const auto& a : actuator)
      i.states.push_back(
          {a + "_ctrl", "-", "the control last applied to " + a + " (for acceleration sensors)"});

  // Inputs: the actuators' controls.
  for (int a = 0; a < nu_; ++a) {
    const bool limited = m->actuator_ctrllimited[a] != 0;
    const double lo = limited ? m->actuator_ctrlrange[2 * a] : -kInf;
    const double hi = limited ? m->actuator_ctrlrange[2 * a + 1] : kInf;
    const int trn = m->actuator_trnid[2 * a];
    std::string on;
    if (m->actuator_trntype[a] == mjTRN_JOINT)
      on = " on joint " + usable_name(m, mjOBJ_JOINT, trn, "joint");
    i.inputs.push_back(
        {actuator[static_cast<std::size_t>(a)], "-",
         fmt::format("control of actuator {}{} (gear {})", actuator[static_cast<std::size_t>(a)],
                     on, m->actuator_gear[6 * a]),
         lo, hi});
    u_lo_.push_back(lo);
    u_hi_.push_back(hi);
  }

  // Outputs: the sensors, then the positions of the bodies asked for.
  for (int s = 0; s < m->nsensor; ++s) {
    const std::string n = usable_name(m, mjOBJ_SENSOR, s, "sensor");
    const int dim = m->sensor_dim[s];
    const std::string unit = sensor_unit(m->sensor_type[s]);
    for (int k = 0; k < dim; ++k)
      i.outputs.push_back(
          {dim == 1 ? n : fmt::format("{}_{}", n, k), unit,
           dim == 1 ? "sensor " + n : fmt::format("sensor {}, component {}", n, k)});
  }
  std::vector<std::string> body_names;
  for (int b = 0; b < m->nbody; ++b) {
    const char* bn = mj_id2name(m, mjOBJ_BODY, b);
    if (bn && *bn) body_names.push_back(bn);
  }
  for (std::size_t k = 0; k < spec_.bodies.size(); ++k) {
    const std::string& b = spec_.bodies[k];
    const int id = mj_name2id(m, mjOBJ_BODY, b.c_str());
    if (id < 0)
      throw ConfigError(fmt::format("plant.bodies[{}]", k),
                        fmt::format("'{}' has no body '{}'{}; bodies: {}", spec_.model, b,
                                    did_you_mean(b, body_names), join_names(body_names)));
    bodies_.push_back(id);
    const std::string n = usable_name(m, mjOBJ_BODY, id, "body");
    for (int c = 0; c < 3; ++c)
      i.outputs.push_back({n + "_" + "xyz"[c], "m",
                           fmt::format("world {} of body {} (its frame's origin)", "xyz"[c], b)});
  }

  // Every name once.
  std::vector<std::pair<std::string, const char*>> seen;
  auto check = [&](const std::vector<Quantity>& qs, const char* what) {
    for (const auto& q : qs) {
      for (const auto& [n, w] : seen)
        if (n == q.name)
          throw ConfigError("plant.model",
                            fmt::format("'{}': the {} '{}' has the name of a {} of the plant; "
                                        "expected distinct names (rename one in the model)",
                                        spec_.model, what, q.name, w));
      seen.emplace_back(q.name, what);
    }
  };
  check(i.states, "state");
  check(i.inputs, "input");
  check(i.outputs, "output");
  free_on_throw.armed = false;
}

MujocoPlant::~MujocoPlant() {
  if (model_) mj_deleteModel(model_);
}

double MujocoPlant::physics_dt() const { return model_->opt.timestep; }

void MujocoPlant::rhs(double, const double*, const double*, double*) const {
  throw std::logic_error("plant 'mujoco' is a MuJoCo simulation: use integrator 'discrete'");
}

std::unique_ptr<PlantWorkspace> MujocoPlant::make_workspace() const {
  auto w = std::make_unique<Workspace>();
  w->m = mj_copyModel(nullptr, model_);
  w->d = mj_makeData(w->m);
  return w;
}

MujocoPlant::Workspace& MujocoPlant::workspace(PlantWorkspace* ws,
                                               std::unique_ptr<PlantWorkspace>& tmp) const {
  if (!ws) {
    tmp = make_workspace();
    ws = tmp.get();
  }
  auto* w = dynamic_cast<Workspace*>(ws);
  if (!w) throw std::logic_error("mujoco plant: workspace of another plant");
  return *w;
}

// Writes x into the workspace: everything MuJoCo carries from one step to the next.
void MujocoPlant::load(Workspace& w, const double* x) const {
  mjData* d = w.d;
  const double* p = x;
  std::copy(p, p + nq_, d->qpos);
  p += nq_;
  std::copy(p, p + nv_, d->qvel);
  p += nv_;
  std::copy(p, p + na_, d->act);
  p += na_;
  std::copy(p, p + nv_, d->qacc_warmstart);
  p += nv_;
  if (ctrl_in_state_)
    std::copy(p, p + nu_, d->ctrl);
  else
    std::fill(d->ctrl, d->ctrl + nu_, 0.0);
  d->time = 0.0;
  for (int k = 0; k < mjNWARNING; ++k) d->warning[k].number = 0;
}

void MujocoPlant::discrete_step(const double* x, const double* u, double dt, double* x_next) const {
  discrete_step_with(nullptr, x, u, dt, x_next);
}

void MujocoPlant::discrete_step_with(PlantWorkspace* ws, const double* x, const double* u,
                                     double dt, double* x_next) const {
  std::unique_ptr<PlantWorkspace> tmp;
  Workspace& w = workspace(ws, tmp);
  load(w, x);
  const long n = std::max(1L, std::lround(dt / model_->opt.timestep));
  w.m->opt.timestep = dt / static_cast<double>(n);  // exactly n steps per control period
  for (int k = 0; k < nu_; ++k)
    w.d->ctrl[k] =
        clip(u[k], u_lo_[static_cast<std::size_t>(k)], u_hi_[static_cast<std::size_t>(k)]);
  for (long s = 0; s < n; ++s) {
    mj_step(w.m, w.d);
    // MuJoCo resets the data silently after a bad acceleration; that is a failed step here.
    if (w.d->warning[mjWARN_BADQACC].number > 0)
      throw IntegrationError("mujoco plant: MuJoCo met a non-finite or huge acceleration");
  }
  const mjData* d = w.d;
  double* o = x_next;
  o = std::copy(d->qpos, d->qpos + nq_, o);
  o = std::copy(d->qvel, d->qvel + nv_, o);
  o = std::copy(d->act, d->act + na_, o);
  o = std::copy(d->qacc_warmstart, d->qacc_warmstart + nv_, o);
  if (ctrl_in_state_) std::copy(d->ctrl, d->ctrl + nu_, o);
}

void MujocoPlant::outputs(PlantWorkspace* ws, const double* x, double* y) const {
  if (info_.outputs.empty()) return;
  std::unique_ptr<PlantWorkspace> tmp;
  Workspace& w = workspace(ws, tmp);
  load(w, x);
  mj_forward(w.m, w.d);
  const mjData* d = w.d;
  y = std::copy(d->sensordata, d->sensordata + sensor_values_, y);
  for (const int b : bodies_) y = std::copy(d->xpos + 3 * b, d->xpos + 3 * b + 3, y);
}

void MujocoPlant::complete_state(double* x) const {
  for (const auto& q : quats_) {
    const int qa = q.qadr + (q.free ? 3 : 0);
    const bool zero_quat = x[qa] == 0 && x[qa + 1] == 0 && x[qa + 2] == 0 && x[qa + 3] == 0;
    if (!zero_quat) continue;
    const bool zero_pos = !q.free || (x[q.qadr] == 0 && x[q.qadr + 1] == 0 && x[q.qadr + 2] == 0);
    const int from = zero_pos ? q.qadr : qa;
    for (int k = from; k < qa + 4; ++k) x[k] = model_->qpos0[k];
  }
}

}  // namespace rlx
