#pragma once
// The scripted log grasp of the forestry crane (001 chapter 4, plant `crane`): rise to a hover
// height, approach over the log with open jaws and the yaw aligned, descend until the upper plate
// is on the log, close, lift 0.6 m while squeezing. Reads the plant's outputs by name, so it
// knows no MuJoCo. `close_early` closes the jaws during the approach (a failure case).
// `rlx simulate --policy grasp | grasp_early` reaches it through plants/scripted_policies.hpp.
#include "core/control/scripted_policy.hpp"

namespace rlx {

class GraspPolicy final : public ScriptedPolicy {
 public:
  // Throws ConfigError("plant.type") when the env has no crane variables.
  GraspPolicy(Env& env, bool close_early);
  // Restarts at the approach when the env is at step 0.
  void act(const Env& env, Rng& rng, double* u) override;

 private:
  enum class Phase { approach, descend, close, lift };
  void next(Phase p);

  bool close_early_;
  Phase phase_ = Phase::approach;
  int dwell_ = 0, timer_ = 0;  // steps the phase's exit condition has held / in the phase
  double z_lift_ = 0.0;
  bool risen_ = false;  // the approach has reached the hover height
  const double *gx_, *gy_, *gz_, *gphi_, *lx_, *ly_, *lz_, *lphi_, *d_, *q8_, *t1_, *t2_, *t3_,
      *plate_, *jaw_ratio_;
  double umax_[6] = {1, 1, 1, 1, 1, 1};
};

}  // namespace rlx
