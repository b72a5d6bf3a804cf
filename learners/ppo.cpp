// PPO, read top to bottom like CleanRL's ppo_continuous_action.py, with SB3's choices:
// rollout of n_steps x n_envs, GAE(lambda), n_epochs passes of shuffled minibatches.
#include "learners/ppo.hpp"

#include <algorithm>
#include <cmath>

#include "learners/specs.hpp"

namespace rlx {

Ppo::Ppo(const PpoConfig& cfg, const OnPolicyConfig& net, Rng& rng) : cfg_(cfg), ac_(net, rng) {
  const nn::AdamConfig adam{cfg.learning_rate, 0.9, 0.999, 1e-5};  // SB3: Adam eps 1e-5
  opt_actor_ = nn::Adam<float>(ac_.actor.num_params(), adam);
  opt_critic_ = nn::Adam<float>(ac_.critic.num_params(), adam);
  opt_log_std_ = nn::Adam<float>(ac_.log_std.size(), adam);
  dlogp_.resize(cfg.batch_size);
  dvalue_.resize(cfg.batch_size);
}

bool Ppo::update(Rng& rng, LearnerMetrics& metrics) {
  if (!ready_) return false;
  ready_ = false;
  GaussianActorCritic& ac = ac_;
  const int n_total = ac.buffer.size();
  const float clip = static_cast<float>(cfg_.clip_range);
  double sum_pg = 0, sum_vf = 0, sum_kl = 0, sum_clipfrac = 0;
  long n_minibatches = 0;
  bool continue_training = true;
  for (int epoch = 0; epoch < cfg_.n_epochs && continue_training; ++epoch) {
    random_permutation(perm_, n_total, rng);
    for (int start = 0; start < n_total; start += cfg_.batch_size) {
      const int n = std::min(cfg_.batch_size, n_total - start);
      ac.gather(perm_.data() + start, n);
      ac.evaluate_minibatch();
      auto adv = ac.mb_adv.head(n);
      // SB3: advantages normalised per minibatch, torch.std (unbiased) + 1e-8.
      if (cfg_.normalize_advantage && n > 1) {
        const float mean = adv.mean();
        const float std =
            std::sqrt((adv.array() - mean).square().sum() / static_cast<float>(n - 1));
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
        if (cfg_.clip_range_vf) {
          const float c = static_cast<float>(*cfg_.clip_range_vf);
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
      if (cfg_.target_kl && kl > 1.5 * *cfg_.target_kl) {
        continue_training = false;
        break;
      }
      // loss = pg + ent_coef * (-entropy) + vf_coef * vf; entropy = sum log_std + const.
      ac.zero_grad();
      ac.backward_minibatch(dlogp_.head(n), dvalue_.head(n), -static_cast<float>(cfg_.ent_coef));
      ac.clip_grad_norm(static_cast<float>(cfg_.max_grad_norm));
      opt_actor_.step(ac.actor.params(), ac.actor.grad());
      opt_critic_.step(ac.critic.params(), ac.critic.grad());
      opt_log_std_.step(ac.log_std, ac.log_std_grad);
      sum_pg += pg;
      sum_vf += vf;
      sum_kl += kl;
      sum_clipfrac += clipped / n;
      ++n_minibatches;
      ++n_updates_;
    }
  }
  // Explained variance of the rollout's value predictions (SB3 logs it).
  const auto& R = ac.buffer.returns;
  const float var_r = (R.array() - R.mean()).square().mean();
  const auto diff = (R - ac.buffer.values).eval();
  const float var_d = (diff.array() - diff.mean()).square().mean();
  ac.buffer.reset();
  const double nm = std::max<long>(n_minibatches, 1);
  metrics.set("policy_loss", sum_pg / nm);
  metrics.set("value_loss", sum_vf / nm);
  metrics.set("entropy", ac.entropy());
  metrics.set("approx_kl", sum_kl / nm);
  metrics.set("clip_fraction", sum_clipfrac / nm);
  metrics.set("explained_variance", var_r > 0 ? 1.0 - var_d / var_r : 0.0);
  metrics.set("std", std::exp(ac.log_std.mean()));
  metrics.set("n_updates", static_cast<double>(n_updates_));
  return true;
}

void Ppo::save(TensorStore& out) const {
  ac_.save(out, "");
  save_adam(out, "adam.actor", opt_actor_);
  save_adam(out, "adam.critic", opt_critic_);
  save_adam(out, "adam.log_std", opt_log_std_);
  out.put_int("ppo.n_updates", n_updates_);
  out.put_int("ppo.ready", ready_ ? 1 : 0);
}

void Ppo::load(const TensorStore& in) {
  ac_.load(in, "");
  load_adam(in, "adam.actor", opt_actor_);
  load_adam(in, "adam.critic", opt_critic_);
  load_adam(in, "adam.log_std", opt_log_std_);
  n_updates_ = in.get_int("ppo.n_updates");
  ready_ = in.get_int("ppo.ready") != 0;
}

namespace {

std::unique_ptr<Learner> make_ppo(const LearnerConfig& cfg, const LearnerContext& ctx, Rng& rng) {
  const LearnerSpec spec = ppo_spec();
  const HyperParams hp(cfg, spec);
  PpoConfig c;
  c.learning_rate = hp.number("learning_rate");
  c.n_steps = static_cast<int>(hp.integer("n_steps"));
  c.batch_size = static_cast<int>(hp.integer("batch_size"));
  c.n_epochs = static_cast<int>(hp.integer("n_epochs"));
  c.clip_range = hp.number("clip_range");
  c.clip_range_vf = none_or_number(hp.text("clip_range_vf"), "clip_range_vf");
  c.target_kl = none_or_number(hp.text("target_kl"), "target_kl");
  c.normalize_advantage = hp.boolean("normalize_advantage");
  c.ent_coef = hp.number("ent_coef");
  c.vf_coef = hp.number("vf_coef");
  c.max_grad_norm = hp.number("max_grad_norm");
  OnPolicyConfig net = read_on_policy_config(hp, ctx);
  net.n_steps = c.n_steps;
  net.gamma = static_cast<float>(hp.number("gamma"));
  net.gae_lambda = static_cast<float>(hp.number("gae_lambda"));
  return std::make_unique<Ppo>(c, net, rng);
}

}  // namespace

LearnerSpec ppo_spec() {
  using K = HyperParam::Kind;
  LearnerSpec s;
  s.name = "ppo";
  s.summary = "Proximal Policy Optimization, clipped surrogate, Gaussian policy (SB3 PPO)";
  s.source = "Schulman et al. 2017, arXiv:1707.06347; Stable-Baselines3 PPO defaults";
  s.continuous_actions = true;
  s.on_policy = true;
  s.params = {
      {"learning_rate", K::number, "3e-4", "Adam step size (eps 1e-5 as SB3)", 0, 10},
      {"n_steps", K::integer, "2048", "steps per env per rollout (rollout = n_steps x n_envs)", 1,
       1e8},
      {"batch_size", K::integer, "64", "minibatch size", 1, 1e8},
      {"n_epochs", K::integer, "10", "passes over each rollout", 1, 1e6},
      {"gamma", K::number, "0.99", "discount factor", 0, 1},
      {"gae_lambda", K::number, "0.95", "GAE lambda (1 = Monte-Carlo advantage)", 0, 1},
      {"clip_range", K::number, "0.2", "policy ratio clip epsilon (eq. 7)", 0, 10},
      {"clip_range_vf", K::text, "none", "value clip around the old value, or none"},
      {"normalize_advantage", K::boolean, "true", "normalise advantages per minibatch"},
      {"ent_coef", K::number, "0.0", "entropy bonus coefficient", -1e6, 1e6},
      {"vf_coef", K::number, "0.5", "value loss coefficient", 0, 1e6},
      {"max_grad_norm", K::number, "0.5", "global gradient norm clip", 1e-12, 1e12},
      {"target_kl", K::text, "none", "stop the epochs when approx KL > 1.5 target_kl, or none"},
  };
  add_network_params(s.params);
  s.make = &make_ppo;
  return s;
}

}  // namespace rlx
