// Gymnasium Pendulum-v1's reward, for comparing against reference trainers on that task.
// Gymnasium computes it in step() from the state BEFORE the update and the clipped torque:
//   costs = angle_normalize(th)^2 + 0.1 thdot^2 + 0.001 u^2,  reward = -costs.
#include <algorithm>
#include <cmath>
#include <memory>

#include "rewards/term_support.hpp"
#include "rewards/terms.hpp"

namespace rlx::reward_detail {
namespace {

using Kind = RewardParam::Kind;

class GymPendulumTerm final : public RewardTerm {
 public:
  GymPendulumTerm(Formula prev_theta, Formula prev_omega, Formula u, double max_torque)
      : prev_theta_(std::move(prev_theta)),
        prev_omega_(std::move(prev_omega)),
        u_(std::move(u)),
        max_torque_(max_torque) {}
  double evaluate() const override {
    // Gymnasium folds into [-pi, pi), wrap_pi into (-pi, pi]; they differ only at +-pi,
    // where the square is the same.
    const double th = wrap_pi(prev_theta_.eval());
    const double thdot = prev_omega_.eval();
    const double u = std::clamp(u_.eval(), -max_torque_, max_torque_);
    return -(th * th + 0.1 * thdot * thdot + 0.001 * u * u);
  }

 private:
  Formula prev_theta_, prev_omega_, u_;
  double max_torque_;
};

std::unique_ptr<RewardTerm> make_gym_pendulum(const RewardConfig& cfg, const RewardSpec& spec,
                                              VarTable& vars, const std::string& key) {
  const Params p(cfg, spec, key);
  Formula theta = p.prev_formula("theta", vars);
  Formula omega = p.prev_formula("omega", vars);
  Formula u = p.formula("u", vars);
  return std::make_unique<GymPendulumTerm>(std::move(theta), std::move(omega), std::move(u),
                                           p.positive("max_torque"));
}

}  // namespace

RewardSpec gym_pendulum_spec() {
  return {"gym_pendulum",
          "Gymnasium Pendulum-v1 reward, on the state before the step",
          "r = -(wrap(prev_theta)^2 + 0.1 prev_omega^2 + 0.001 clip(u, -max_torque, max_torque)^2)",
          "Gymnasium Pendulum-v1 (not in the seeds; the reference trainer's task, DESIGN.md)",
          {{"theta", Kind::expression, "theta",
            "pendulum angle [rad], 0 = upright; evaluated on the prev_ values"},
           {"omega", Kind::expression, "omega",
            "angular velocity [rad/s]; evaluated on the prev_ values"},
           {"u", Kind::expression, "u", "applied torque [N m] (an input)"},
           {"max_torque", Kind::number, "2", "torque clip of the cost [N m] (Pendulum-v1: 2)"}},
          false,
          &make_gym_pendulum};
}

}  // namespace rlx::reward_detail
