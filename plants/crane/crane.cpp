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

struct Crane::Workspace final : PlantWorkspace {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  double diameter = -1.0;  // the log size m was last set to
  ~Workspace() override {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

const Schema<CraneParams>& Crane::schema() {
  using P = CraneParams;
  static const Schema<P> s =
      Schema<P>("plant crane")
          .number("base_height", &P::base_height, "m",
                  "height of F0 above the ground (not in the thesis; 1.5 puts the jaw tips of "
                  "the Table 4.4 pose 1.33 m up, above the largest log on its supports)",
                  0.0, 10.0)
          .boolean("q1_from_log", &P::q1_from_log,
                   "true: the initial q1 (env.init.q1) is the offset rand() of Table 4.4 and the "
                   "crane starts at q1 = pi/2 - l_theta0 + q1, over the log; false: q1 as given")
          .boolean("start_over_log", &P::start_over_log,
                   "ours, not the thesis's: true: the episode starts with the wrist over the "
                   "log's centre (radius l_r0) and the lowest jaw tine start_clearance above the "
                   "log's top, q2, q3 and the hanging q5 solved from Table 4.2 (env.init's q2, q3, "
                   "q5 are then replaced; q1, q4, q6, q7, q8 as given); false: Table 4.4's joints "
                   "as given (the grapple 1.1-1.4 m above the target point)")
          .number("start_clearance", &P::start_clearance, "m",
                  "ours: gap between the lowest jaw tine (jaws at q8 = 1, hanging) and the log's "
                  "top at the start (start_over_log)",
                  0.0, 2.0)
          .number("limit_margin", &P::limit_margin, "rad or m",
                  "ours: MuJoCo's joint stops and the servo reference ranges of q1-q4 lie this "
                  "far beyond Table 4.1, so the arm can be driven past its range and the "
                  "scenarios' termination at range + 0.01 fires; 0: the references stop at the "
                  "range and the termination (almost) never fires. The jaws (open and closed are "
                  "their working ends) and the passive q5, q6 keep Table 4.1's stops",
                  0.0, 0.5)
          .number("physics_dt", &P::physics_dt, "s",
                  "MuJoCo time step (not in the thesis); the control period is split into "
                  "round(dt / physics_dt) steps. Default 0.00625 with servo_damping_in_joint: the "
                  "scripted grasp's outcomes match those of the 2 ms step with the damping in "
                  "the actuators (the model before issue 29) in 89 of 90 episodes (8.3 ms: 85, "
                  "10 ms: 84; docs/plants.md)",
                  1e-5, 0.05)
          .boolean("implicit", &P::implicit,
                   "false (default): MuJoCo's semi-implicit Euler, stable with these servos at "
                   "the 2 ms step and half the cost; true: MuJoCo 2.2's implicit integrator, "
                   "which differentiates every velocity-dependent force including Coriolis "
                   "(docs/plants.md; crane figures before 2026-12-23 used it)")
          .boolean("servo_damping_in_joint", &P::servo_damping_in_joint,
                   "true (default): each servo's velocity term kv dq is the joint's damping, which "
                   "MuJoCo's "
                   "Euler step integrates implicitly, so the step may exceed the ~3 ms at which "
                   "the explicit kv of the boom servo oscillates; it then also acts while the "
                   "motor is at its force limit (ours, docs/plants.md)")
          .boolean("elliptic_cone", &P::elliptic_cone,
                   "true: MuJoCo's elliptic friction cones (fewer constraint rows with the "
                   "condim-6 rolling contacts); false: pyramidal cones, as before issue 29")
          .number("u1_max", &P::u1_max, "rad/s",
                  "slewing speed set-point range +-u1_max (not in the thesis)", 1e-6, 10)
          .number("u2_max", &P::u2_max, "rad/s", "boom speed set-point range", 1e-6, 10)
          .number("u3_max", &P::u3_max, "rad/s", "arm speed set-point range", 1e-6, 10)
          .number("u4_max", &P::u4_max, "m/s", "telescope speed set-point range", 1e-6, 10)
          .number("u7_max", &P::u7_max, "rad/s", "rotator speed set-point range", 1e-6, 20)
          .number("u8_max", &P::u8_max, "1/s", "jaw speed set-point range (q8 units per s)", 1e-6,
                  20)
          .number("kp_slew", &P::kp_slew, "N m/rad",
                  "servo stiffness of q1: force = kp (q_ref - q) - kv dq within +-f, q_ref' = u "
                  "(a velocity-controlled motor that holds still at u = 0; the thesis names "
                  "velocity-controlled motors only)",
                  0.0, 1e10)
          .number("kp_boom", &P::kp_boom, "N m/rad", "servo stiffness of q2", 0.0, 1e10)
          .number("kp_arm", &P::kp_arm, "N m/rad", "servo stiffness of q3", 0.0, 1e10)
          .number("kp_tele", &P::kp_tele, "N/m", "servo stiffness of q4", 0.0, 1e10)
          .number("kp_rot", &P::kp_rot, "N m/rad", "servo stiffness of q7", 0.0, 1e10)
          .number("kp_jaw", &P::kp_jaw, "N m/rad",
                  "servo stiffness of the jaw hinge (with q_ref at the closed stop it squeezes "
                  "the log with up to f_jaw)",
                  0.0, 1e10)
          .number("kv_slew", &P::kv_slew, "N m s/rad", "servo damping of q1 (about critical)", 0.0,
                  1e10)
          .number("kv_boom", &P::kv_boom, "N m s/rad", "servo damping of q2", 0.0, 1e10)
          .number("kv_arm", &P::kv_arm, "N m s/rad", "servo damping of q3", 0.0, 1e10)
          .number("kv_tele", &P::kv_tele, "N s/m", "servo damping of q4", 0.0, 1e10)
          .number("kv_rot", &P::kv_rot, "N m s/rad", "servo damping of q7", 0.0, 1e10)
          .number("kv_jaw", &P::kv_jaw, "N m s/rad", "servo damping of the jaw hinge", 0.0, 1e10)
          .number("f_slew", &P::f_slew, "N m", "torque limit of q1", 0.0, 1e9)
          .number("f_boom", &P::f_boom, "N m",
                  "torque limit of q2 (holds boom, arm and a 0.8 m log at full reach)", 0.0, 1e9)
          .number("f_arm", &P::f_arm, "N m", "torque limit of q3", 0.0, 1e9)
          .number("f_tele", &P::f_tele, "N", "force limit of q4", 0.0, 1e9)
          .number("f_rot", &P::f_rot, "N m", "torque limit of q7", 0.0, 1e9)
          .number("f_jaw", &P::f_jaw, "N m", "torque limit of the jaw hinge (the squeeze)", 0.0,
                  1e9)
          .number("m_column", &P::m_column, "kg",
                  "column mass (the thesis gives only the 1981 kg total with the truck)", 1e-3, 1e5)
          .number("m_boom", &P::m_boom, "kg", "boom (q2 link) mass", 1e-3, 1e5)
          .number("m_arm", &P::m_arm, "kg", "arm (q3 link) mass", 1e-3, 1e5)
          .number("m_tele", &P::m_tele, "kg", "mass of each telescope stage", 1e-3, 1e5)
          .number("m_link", &P::m_link, "kg", "mass of the tip/tilt links (q5, q6)", 1e-3, 1e4)
          .number("m_grapple", &P::m_grapple, "kg", "rotator, grapple body and upper plate", 1e-3,
                  1e4)
          .number("m_jaw", &P::m_jaw, "kg", "mass of each jaw", 1e-3, 1e4)
          .number("armature", &P::armature, "kg m^2",
                  "rotor inertia added to every joint (numerical regularisation; jaws 1/10)", 0.0,
                  1e4)
          .number("damping_tip", &P::damping_tip, "N m s/rad",
                  "damping of the passive tip joint q5 (swinging decays in a few seconds)", 0.0,
                  1e6)
          .number("damping_tilt", &P::damping_tilt, "N m s/rad",
                  "damping of the passive tilt joint q6", 0.0, 1e6)
          .number("jaw_ratio", &P::jaw_ratio, "rad",
                  "jaw rotation per unit q8; q8 = 1 is Table 4.2's straight jaws, q8 = 0 open "
                  "(tips 1.5 m apart), q8 = 3 closed",
                  0.05, 2.0)
          .number("jaw_radius", &P::jaw_radius, "m", "radius of the jaw tines", 0.005, 0.2)
          .number("plate_depth", &P::plate_depth, "m",
                  "underside of the upper plate below the wrist: 0.125 so that policy B's "
                  "g_zoff = 0.125 + d/2 puts the log against it",
                  0.03, 0.8)
          .number("log_length", &P::log_length, "m", "log length (Table 4.3: 4 m)", 0.5, 20)
          .number("log_diameter", &P::log_diameter, "m",
                  "log diameter when the episode does not set the state d", 0.05, 1.0)
          .number("log_density", &P::log_density, "kg/m^3",
                  "wood density (not in the thesis; 600 is a seasoned conifer)", 1.0, 2000)
          .boolean("supports", &P::supports,
                   "true: the log rests on two support bars (training); false: on the ground "
                   "(the evaluation variant of section 4.4.3)")
          .number("support_height", &P::support_height, "m",
                  "top of the support bars (Table 4.3's l_z = 0.2 + d/2)", 0.0, 2.0)
          .number("support_spacing", &P::support_spacing, "m",
                  "distance between the support bars along the log (not in the thesis)", 0.1, 10)
          .number("friction", &P::friction, "-", "sliding friction of every contact", 0.0, 5.0)
          .number("rolling_resistance", &P::rolling_resistance, "-",
                  "ours: rolling resistance coefficient of the log on the ground and the support "
                  "bars (MuJoCo condim-6 rolling friction: a torque up to rolling_resistance x "
                  "d/2 x the normal force opposes rolling, as soil, bark and branch stubs do; "
                  "0.25 stops a log pushed at 1 m/s across its axis within 0.3 m, whatever its "
                  "diameter; 0: sliding friction only, the log rolls on for ever)",
                  0.0, 2.0)
          .number("contact_timeconst", &P::contact_timeconst, "s",
                  "contact softness (MuJoCo solref time constant; at least 2 physics_dt)", 1e-4,
                  1.0)
          .number("contact_tol", &P::contact_tol, "m",
                  "a grapple part within this distance of the log counts as touching (t1-t3)", 0.0,
                  0.1);
  return s;
}

const PlantInfo& Crane::static_info() {
  static const PlantInfo info = [] {
    PlantInfo i;
    i.name = "crane";
    i.summary = "forestry crane grasping a log (001 chapter 4), MuJoCo contact simulation";
    i.equation =
        "001 Tables 4.1-4.4, eqs. (4.1)-(4.6): 8-DoF standard-DH chain of Table 4.2 "
        "(telescope stages coupled on q4, jaws on q8), velocity servos on q1-q4, q7, q8, "
        "passive q5, q6; a free 4 m log on two support bars or the ground";
    i.assumptions =
        "A discrete map: MuJoCo 2.2 steps the control period in round(dt / physics_dt) steps "
        "(integrator 'discrete'). The state is the full simulator state (joints, the log's free "
        "joint, the solver warm start) plus the episode constants d, l_r0, l_theta0, l_phi0; "
        "set them with env.init (Table 4.3/4.4) and complete_state places the log at rest. "
        "Fixed base (F0 welded base_height above the ground, no truck). q8 = 0 is open and 3 "
        "closed (the thesis's prose; Table 4.2 is the jaw pose q8 = 1); each jaw turns "
        "jaw_ratio (q8 - 1). The twins q4b, q8b follow q4, q8 through MuJoCo equality "
        "constraints. The log is a capsule of the log's radius and overall length (rounded "
        "ends, fast analytic contacts) with a solid cylinder's mass and inertia. l_phi = 0 is "
        "the log along +y, across the jaws at g_phi = q1 - q7 = 0; l_theta is measured from "
        "+y (log at (l_r sin l_theta, l_r cos l_theta)). World frame: F0's axes, z from the "
        "ground. Masses, gains, limits, damping, friction and steps are not in the thesis: "
        "see the parameters and docs/plants.md.";
    const char* qnames[8] = {"q1", "q2", "q3", "q4", "q5", "q6", "q7", "q8"};
    const char* qdocs[8] = {"slewing joint",
                            "boom joint",
                            "arm joint",
                            "telescopic extension",
                            "tip joint (passive)",
                            "tilt joint (passive)",
                            "rotator",
                            "grapple jaws (0 open, 3 closed)"};
    for (int k = 0; k < 8; ++k)
      i.states.push_back({qnames[k], k == 3 ? "m" : "rad", qdocs[k],
                          k == 6 ? -kInf : crane::kLower[static_cast<std::size_t>(k)],
                          k == 6 ? kInf : crane::kUpper[static_cast<std::size_t>(k)]});
    i.states.push_back({"q4b", "m", "second telescope stage (follows q4)", 0.0, 4.47});
    i.states.push_back({"q8b", "rad", "second jaw (follows q8)", 0.0, 3.0});
    for (const char* c : {"x", "y", "z"})
      i.states.push_back({std::string("log_") + c, "m", "log centre of mass (world)"});
    for (const char* c : {"qw", "qx", "qy", "qz"})
      i.states.push_back({std::string("log_") + c, "-", "log orientation quaternion"});
    for (int k = 0; k < 8; ++k)
      i.states.push_back({std::string("d") + qnames[k], k == 3 ? "m/s" : "rad/s",
                          std::string("velocity of ") + qnames[k]});
    i.states.push_back({"dq4b", "m/s", "velocity of q4b"});
    i.states.push_back({"dq8b", "rad/s", "velocity of q8b"});
    for (const char* c : {"vx", "vy", "vz"})
      i.states.push_back({std::string("log_") + c, "m/s", "log linear velocity (world)"});
    for (const char* c : {"wx", "wy", "wz"})
      i.states.push_back({std::string("log_") + c, "rad/s", "log angular velocity (log frame)"});
    for (int k = 0; k < 16; ++k)
      i.states.push_back({"warm" + std::to_string(k), "-",
                          "MuJoCo solver warm start (qacc_warmstart), kept so a resumed run "
                          "continues bit for bit"});
    for (const char* r : {"ref1", "ref2", "ref3", "ref4", "ref7", "ref8"})
      i.states.push_back({r, "rad or m", "servo reference q_ref of the joint (MuJoCo act)"});
    i.states.push_back({"d", "m",
                        "log diameter, constant in an episode (0: log_diameter); Table 4.3's range",
                        0.2, 0.8});
    // Table 4.3's initial ranges (start_over_log needs a log within the crane's reach).
    i.states.push_back({"l_r0", "m", "initial log distance from F0 (Table 4.3)", 5.0, 7.0});
    i.states.push_back(
        {"l_theta0", "rad", "initial log polar angle, from +y (Table 4.3)", -0.26, 0.26});
    i.states.push_back({"l_phi0", "rad", "initial log yaw (Table 4.3)", -kPi / 2, kPi / 2});
    i.inputs = {
        {"u1", "rad/s", "slewing speed set point", -0.3, 0.3},
        {"u2", "rad/s", "boom speed set point", -0.3, 0.3},
        {"u3", "rad/s", "arm speed set point", -0.3, 0.3},
        {"u4", "m/s", "telescope speed set point", -0.3, 0.3},
        {"u7", "rad/s", "rotator speed set point", -1.0, 1.0},
        {"u8", "1/s", "jaw speed set point (q8 per s; positive closes)", -1.0, 1.0},
    };
    i.outputs = {
        {"t1", "-", "jaw 1 touches the log (1/0)", 0, 1},
        {"t2", "-", "jaw 2 touches the log (1/0)", 0, 1},
        {"t3", "-", "the upper plate touches the log (1/0)", 0, 1},
        {"g_x", "m", "grapple (wrist, frame 8) position d_g, eq. (4.4), world"},
        {"g_y", "m", "d_g, y"},
        {"g_z", "m", "d_g, z above the ground"},
        {"g_phi", "rad", "grapple yaw q1 - q7, eq. (4.6)"},
        {"l_x", "m", "log centre of mass, x"},
        {"l_y", "m", "log centre of mass, y"},
        {"l_z", "m", "log centre of mass height above the ground (Table 4.3)"},
        {"l_r", "m", "log distance from F0's axis (Table 4.3)"},
        {"l_theta", "rad", "log polar angle from +y (Table 4.3)"},
        {"l_phi", "rad", "log yaw, folded into [-pi/2, pi/2) (Table 4.3)"},
        {"l_z0", "m", "the log's rest height: support_height (with supports) + d/2"},
        {"z_min", "m", "lowest point of any crane collision part or the log (< 0: in the ground)"},
    };
    i.params = schema().describe();
    i.default_integrator = "discrete";
    i.default_substeps = 1;
    i.default_dt = 0.05;  // not in the thesis: 1000 steps = 50 s episodes
    i.discrete = true;
    return i;
  }();
  return info;
}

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
