// DDPG = SB3's TD3 with n_critics 1, policy_delay 1, target_noise_clip 0 (stable_baselines3/
// ddpg/ddpg.py passes exactly these to TD3). Lillicrap et al. Algorithm 1:
//   y = r + gamma (1 - terminated) Q'(s', mu'(s'))
//   critic: minimise loss(Q(s, a), y); actor: ascend (1/B) sum dQ/da|_{a = mu(s)} dmu/dtheta
//   targets: theta' <- tau theta + (1 - tau) theta'
#include "learners/ddpg.hpp"

#include "learners/specs.hpp"

namespace rlx {
namespace {

std::unique_ptr<Learner> make_ddpg(const LearnerConfig& cfg, const LearnerContext& ctx, Rng& rng) {
  offp::check_context("ddpg", ctx);
  Td3Config c;
  c.ac = ddpg_schema("learner ddpg").read(cfg.values, "learner");
  offp::resolve_common(c.ac.common, ctx);
  c.n_critics = 1;
  c.policy_delay = 1;
  c.target_policy_noise = 0.0;
  c.target_noise_clip = 0.0;
  return make_td3_learner("ddpg", c, ctx, rng);
}

}  // namespace

LearnerSpec ddpg_spec() {
  LearnerSpec s;
  s.name = "ddpg";
  s.summary = "Deep Deterministic Policy Gradient: one critic, target networks, replay";
  s.source = "Lillicrap et al. 2016 (arXiv:1509.02971); Stable-Baselines3 DDPG defaults";
  s.continuous_actions = true;
  s.on_policy = false;
  s.updates_every = 100;  // an update at (nearly) every env step
  // SB3 DDPG defaults; 003 Table 5 would be actor_learning_rate 1e-4, critic_learning_rate
  // 3e-4, batch_size 128, tau 0.001, actor_hidden [64, 64, 64], critic_hidden [32, 32, 32],
  // critic_loss mae, noise_type ornstein_uhlenbeck with noise_sigma 0.2.
  s.params = ddpg_schema("learner ddpg").describe();
  s.make = &make_ddpg;
  return s;
}

}  // namespace rlx
