#pragma once
// The log-grasping forestry crane of seed 001 chapter 4 (Tables 4.1-4.4, eqs. 4.1-4.6),
// simulated with MuJoCo: a discrete map x_next = F(x, u, dt) over the full simulator state.
//
// The state vector IS the MuJoCo state (joint positions and velocities, the log's free
// joint, the solver's warm start) plus the episode's constants (log diameter d and initial
// pose, which place the log and the support bars), so checkpoints, --resume and --jobs need
// nothing else; the mjData the plant steps in is a PlantWorkspace the caller owns, rewritten
// from x on every call. Contacts and poses are outputs (PlantInfo::outputs).
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"
#include "plants/crane/crane_model.hpp"

struct mjModel_;

namespace rlx {

class Crane final : public Plant {
 public:
  // Indices into the state vector.
  enum State : int {
    kQ1 = 0,  // q1..q8 at 0..7 (Table 4.1 units; q8 the jaw coordinate, 0 open, 3 closed)
    kQ4b = 8,
    kQ8b = 9,
    kLogPos = 10,  // x, y, z [m], then the quaternion w, x, y, z
    kDq1 = 17,     // dq1..dq8, dq4b, dq8b
    kLogVel = 27,  // linear (world) then angular (body) velocity
    kWarm = 33,    // 16 MuJoCo warm-start accelerations (qacc_warmstart)
    kRef = 49,     // 6 servo references (MuJoCo act) of q1, q2, q3, q4, q7, q8
    kD = 55,       // log diameter [m]
    kLr0 = 56,     // initial log pose (Table 4.3): l_r, l_theta, l_phi
    kLtheta0 = 57,
    kLphi0 = 58,
    kNumStates = 59
  };
  // Indices into the outputs.
  enum Output : int {
    kT1 = 0,
    kT2,
    kT3,
    kGx,
    kGy,
    kGz,
    kGphi,
    kLx,
    kLy,
    kLz,
    kLr,
    kLtheta,
    kLphi,
    kLz0,
    kZmin,
    kNumOutputs
  };

  static const PlantInfo& static_info();
  static const Schema<CraneParams>& schema();
  static std::unique_ptr<Plant> make(const OptionValues& values);

  // Generates the MJCF from the parameters and loads it; throws ConfigError("plant.params...")
  // for inconsistent parameters.
  explicit Crane(const CraneParams& p = {});
  ~Crane() override;
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  void discrete_step(const double* x, const double* u, double dt, double* x_next) const override;
  std::unique_ptr<PlantWorkspace> make_workspace() const override;
  void discrete_step_with(PlantWorkspace* ws, const double* x, const double* u, double dt,
                          double* x_next) const override;
  void outputs(PlantWorkspace* ws, const double* x, double* y) const override;
  // Fills the synchronised twins (q4b, q8b), the servo references (= the joints), the log's pose
  // from d and the initial polar pose (resting on the supports or the ground), and d = log_diameter
  // when the episode set none.
  void complete_state(double* x) const override;
  OptionValues param_values() const override { return schema().write(p_); }

  const CraneParams& params() const { return p_; }
  // Frames 1..12 of Table 4.2 in F0 (the crane base), from the simulator's kinematics at x.
  std::array<Eigen::Isometry3d, 12> frames(const double* x) const;
  // The MJCF this instance loaded.
  const std::string& mjcf() const { return mjcf_; }

 private:
  struct Workspace;
  Workspace& workspace(PlantWorkspace* ws, std::unique_ptr<PlantWorkspace>& tmp) const;
  void load(Workspace& w, const double* x) const;
  void store(const Workspace& w, const double* x, double* x_next) const;

  CraneParams p_;
  PlantInfo info_;
  std::string mjcf_;
  mjModel_* model_ = nullptr;
  // Addresses in the MuJoCo model.
  std::array<int, 10> qadr_{}, vadr_{};  // q1..q8, q4b, q8b (q8 = jaw1, q8b = jaw2)
  int log_qadr_ = 0, log_vadr_ = 0, log_body_ = 0, log_geom_ = 0;
  int support_mocap_[2] = {-1, -1};
  std::array<int, 12> frame_body_{};
  std::vector<int> part_of_geom_;  // 1 jaw 1, 2 jaw 2, 3 upper plate, 4 log, 0 other
};

}  // namespace rlx
