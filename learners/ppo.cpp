// PPO, read top to bottom like CleanRL's ppo_continuous_action.py, with SB3's choices:
// rollout of n_steps x n_envs, GAE(lambda), n_epochs passes of shuffled minibatches.
#include "learners/ppo.hpp"

#include <algorithm>
#include <cmath>

#include "core/nn/mlp_store.hpp"
#include "learners/specs.hpp"

namespace rlx {

Ppo::Ppo(const PpoConfig& cfg, const OnPolicyConfig& net, Rng& rng)
    : ActorCriticLearner(net, rng), cfg_(cfg) {
  const nn::AdamConfig adam{cfg.learning_rate, 0.9, 0.999, 1e-5};  // SB3: Adam eps 1e-5
  adam_ = ActorCriticOptimisers<nn::Adam<float>>(ac_, adam);  // = one torch Adam over all three
  dlogp_.resize(cfg.batch_size);
  dvalue_.resize(cfg.batch_size);
}

// One clipped-surrogate step on the rollout columns idx[0..n); false when SB3's KL stop
// ends the epochs before it.
bool Ppo::minibatch_step(const int* idx, int n, Sums& sums) {
  GaussianActorCritic& ac = ac_;
  const float clip = static_cast<float>(cfg_.clip_range);
  ac.gather(idx, n);
  ac.evaluate_minibatch();
  auto adv = ac.mb_adv.head(n);
  // SB3: advantages normalised per minibatch, torch.std (unbiased) + 1e-8.
  if (cfg_.normalize_advantage && n > 1) {
    const float mean = adv.mean();
    const float std = std::sqrt((adv.array() - mean).square().sum() / static_cast<float>(n - 1));
    adv = (adv.array() - mean) / (std + 1e-8f);
  }
  // Clipped surrogate (eq. 7): L = -mean(min(r A, clip(r, 1-eps, 1+eps) A)).
  // Its gradient w.r.t. log pi is -r A / n where the unclipped term is the minimum
  // (always so inside the clip range), else 0.
  double pg = 0, kl = 0, clipped = 0;
  for (int k = 0; k < n; ++k) {
    const float log_ratio = ac.mb_logp(k) - ac.mb_old_logp(k);
    const float r = std::exp(log_ratio);
    const float a = adv(k);
    const float rc = std::clamp(r, 1.0f - clip, 1.0f + clip);
    const float unclipped = r * a, clipped_term = rc * a;
    pg += -std::min(unclipped, clipped_term);
    const bool grad_flows = unclipped <= clipped_term || rc == r;
    dlogp_(k) = grad_flows ? -unclipped / static_cast<float>(n) : 0.0f;
    kl += (r - 1.0f) - log_ratio;  // approx KL, k3 estimator (SB3 / CleanRL)
    clipped += std::abs(r - 1.0f) > clip ? 1.0 : 0.0;
  }
  pg /= n;
  kl /= n;
  // Value loss: mse(R, V), optionally clipped around the old value (clip_range_vf).
  double vf = 0;
  const float vf_scale = static_cast<float>(cfg_.vf_coef) * 2.0f / static_cast<float>(n);
  for (int k = 0; k < n; ++k) {
    float v = ac.mb_values(k);
    float dv_dv = 1.0f;
    if (cfg_.clip_range_vf_value) {
      const float c = static_cast<float>(*cfg_.clip_range_vf_value);
      const float diff = v - ac.mb_old_values(k);
      if (diff > c || diff < -c) dv_dv = 0.0f;
      v = ac.mb_old_values(k) + std::clamp(diff, -c, c);
    }
    const float err = v - ac.mb_returns(k);
    vf += err * err;
    dvalue_(k) = vf_scale * err * dv_dv;
  }
  vf /= n;
  // SB3 stops the epochs once approx KL exceeds 1.5 target_kl (before this step).
  if (cfg_.target_kl_value && kl > 1.5 * *cfg_.target_kl_value) return false;
  // loss = pg + ent_coef * (-entropy) + vf_coef * vf; entropy = sum log_std + const.
  ac.zero_grad();
  ac.backward_minibatch(dlogp_.head(n), dvalue_.head(n), -static_cast<float>(cfg_.ent_coef));
  sums.grad_norm += ac.clip_grad_norm(static_cast<float>(cfg_.max_grad_norm));  // before clipping
  adam_.step(ac);
  sums.pg += pg;
  sums.vf += vf;
  sums.kl += kl;
  sums.clipfrac += clipped / n;
  ++sums.minibatches;
  ++n_updates_;
  return true;
}

bool Ppo::update(Rng& rng, LearnerMetrics& metrics) {
  if (!ready_) return false;
  ready_ = false;
  GaussianActorCritic& ac = ac_;
  const int n_total = ac.buffer.size();
  Sums sums;
  bool continue_training = true;
  for (int epoch = 0; epoch < cfg_.n_epochs && continue_training; ++epoch) {
    random_permutation(perm_, n_total, rng);
    for (int start = 0; start < n_total; start += cfg_.batch_size) {
      const int n = std::min(cfg_.batch_size, n_total - start);
      if (!minibatch_step(perm_.data() + start, n, sums)) {
        continue_training = false;
        break;
      }
    }
  }
  // Explained variance of the rollout's value predictions (SB3 logs it).
  const auto& R = ac.buffer.returns;
  const float var_r = (R.array() - R.mean()).square().mean();
  const auto diff = R - ac.buffer.values;  // an expression: no temporary vector
  const float mean_d = diff.mean();
  const float var_d = (diff.array() - mean_d).square().mean();
  ac.buffer.reset();
  const double nm = std::max<long>(sums.minibatches, 1);
  metrics.set("policy_loss", sums.pg / nm);
  metrics.set("value_loss", sums.vf / nm);
  metrics.set("entropy", ac.entropy());
  metrics.set("approx_kl", sums.kl / nm);
  metrics.set("clip_fraction", sums.clipfrac / nm);
  metrics.set("explained_variance", var_r > 0 ? 1.0 - var_d / var_r : 0.0);
  metrics.set("std", std::exp(ac.log_std.mean()));
  metrics.set("grad_norm", sums.grad_norm / nm);  // mean over the minibatches, before clipping
  metrics.set("learning_rate", cfg_.learning_rate);
  metrics.set("clip_range", cfg_.clip_range);
  metrics.set("n_updates", static_cast<double>(n_updates_));
  return true;
}

void Ppo::visit_state(StateVisitor& v) {
  ac_.visit_state(v, "");
  adam_.visit_state(v, "adam");
  v.value("ppo.n_updates", n_updates_);
  v.value("ppo.ready", ready_);
}

namespace {

std::unique_ptr<Learner> make_ppo(const LearnerConfig& cfg, const LearnerContext& ctx, Rng& rng) {
  PpoConfig c = ppo_schema().read(cfg.values, "learner");
  c.clip_range_vf_value = none_or_number(c.clip_range_vf, "clip_range_vf");
  c.target_kl_value = none_or_number(c.target_kl, "target_kl");
  const OnPolicyConfig net = rollout_config(c, ctx);
  return std::make_unique<Ppo>(c, net, rng);
}

}  // namespace

const Schema<PpoConfig>& ppo_schema() {
  static const Schema<PpoConfig> s = [] {
    using C = PpoConfig;
    Schema<C> t("learner ppo");
    t.number("learning_rate", &C::learning_rate, "", "Adam step size (eps 1e-5 as SB3)", 0, 10);
    t.integer("n_steps", &C::n_steps, "steps per env per rollout (rollout = n_steps x n_envs)", 1,
              1e8);
    t.integer("batch_size", &C::batch_size, "minibatch size", 1, 1e8);
    t.integer("n_epochs", &C::n_epochs, "passes over each rollout", 1, 1e6);
    t.number("gamma", &C::gamma, "", "discount factor", 0, 1);
    t.number("gae_lambda", &C::gae_lambda, "", "GAE lambda (1 = Monte-Carlo advantage)", 0, 1);
    t.number("clip_range", &C::clip_range, "", "policy ratio clip epsilon (eq. 7)", 0, 10);
    t.text("clip_range_vf", &C::clip_range_vf, "value clip around the old value, or none");
    t.boolean("normalize_advantage", &C::normalize_advantage, "normalise advantages per minibatch");
    loss_weight_options(t);
    t.text("target_kl", &C::target_kl, "stop the epochs when approx KL > 1.5 target_kl, or none");
    t.include(network_schema(), &C::net);
    return t;
  }();
  return s;
}

LearnerSpec ppo_spec() {
  LearnerSpec s;
  s.name = "ppo";
  s.summary = "Proximal Policy Optimization, clipped surrogate, Gaussian policy (SB3 PPO)";
  s.source = "Schulman et al. 2017, arXiv:1707.06347; Stable-Baselines3 PPO defaults";
  s.continuous_actions = true;
  s.on_policy = true;
  s.params = ppo_schema().describe();
  s.make = &make_ppo;
  return s;
}

}  // namespace rlx
