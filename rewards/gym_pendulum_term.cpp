// Gymnasium Pendulum-v1's reward, for comparing against reference trainers on that task.
// Gymnasium computes it in step() from the state BEFORE the update and the clipped torque:
//   costs = angle_normalize(th)^2 + 0.1 thdot^2 + 0.001 u^2,  reward = -costs.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "rewards/term_support.hpp"
#include "rewards/terms.hpp"

namespace rlx::reward_detail {
namespace {

struct GymPendulumParams {
  std::string theta = "theta";
  std::string omega = "omega";
  std::string u = "u";
  double max_torque = 2.0;    // Pendulum-v1
  double omega_weight = 0.1;  // Pendulum-v1
};

class GymPendulumTerm final : public RewardTerm {
 public:
  GymPendulumTerm(Formula prev_theta, Formula prev_omega, Formula u, const GymPendulumParams& p)
      : prev_theta_(std::move(prev_theta)),
        prev_omega_(std::move(prev_omega)),
        u_(std::move(u)),
        p_(p) {}
  double evaluate() const override {
    // Gymnasium folds into [-pi, pi), wrap_pi into (-pi, pi]; they differ only at +-pi,
    // where the square is the same.
    const double th = wrap_pi(prev_theta_.eval());
    const double thdot = prev_omega_.eval();
    const double u = std::clamp(u_.eval(), -p_.max_torque, p_.max_torque);
    return -(th * th + p_.omega_weight * thdot * thdot + 0.001 * u * u);
  }

 private:
  Formula prev_theta_, prev_omega_, u_;
  GymPendulumParams p_;
};

Schema<GymPendulumParams> gym_pendulum_schema() {
  using P = GymPendulumParams;
  Schema<P> s(reward_owner("gym_pendulum"));
  s.expression("theta", &P::theta,
               "pendulum angle [rad], 0 = upright; evaluated on the prev_ values");
  s.expression("omega", &P::omega, "angular velocity [rad/s]; evaluated on the prev_ values");
  s.expression("u", &P::u, "applied torque [N m] (an input)");
  s.number("omega_weight", &P::omega_weight, "s^2", "weight of prev_omega^2 (Pendulum-v1: 0.1)", 0);
  s.number("max_torque", &P::max_torque, "N m", "torque clip of the cost (Pendulum-v1: 2)",
           kPositive);
  return s;
}

std::unique_ptr<RewardTerm> make_gym_pendulum(const RewardConfig& cfg, const RewardSpec&,
                                              VarTable& vars, const std::string& key) {
  const GymPendulumParams p = gym_pendulum_schema().read(cfg.values, key);
  Formula theta = compile_prev_formula(p.theta, vars, key, "theta");
  Formula omega = compile_prev_formula(p.omega, vars, key, "omega");
  Formula u = compile_formula(p.u, vars, key, "u");
  return std::make_unique<GymPendulumTerm>(std::move(theta), std::move(omega), std::move(u), p);
}

}  // namespace

RewardSpec gym_pendulum_spec() {
  return {.name = "gym_pendulum",
          .summary = "Gymnasium Pendulum-v1 reward, on the state before the step",
          .formula =
              "r = -(wrap(prev_theta)^2 + omega_weight prev_omega^2 + 0.001 clip(u, -max_torque, "
              "max_torque)^2)",
          .seed = "Gymnasium Pendulum-v1 (not in the seeds; the reference trainer's task)",
          .params = gym_pendulum_schema().describe(),
          .make = &make_gym_pendulum,
          .resolve = &resolve_with<GymPendulumParams, gym_pendulum_schema>};
}

}  // namespace rlx::reward_detail
