// A2C as Stable-Baselines3 A2C; see a2c.hpp.
#include "learners/a2c.hpp"

#include <algorithm>
#include <cmath>

#include "core/config_error.hpp"
#include "core/nn/mlp_store.hpp"
#include "core/nn/param_ops.hpp"
#include "learners/specs.hpp"

namespace rlx {

A2c::A2c(const A2cConfig& cfg, const OnPolicyConfig& net, Rng& rng)
    : ActorCriticLearner(net, rng), cfg_(cfg) {
  if (cfg.use_rms_prop) {
    // SB3 A2C: th.optim.RMSprop(alpha=0.99, eps=rms_prop_eps, weight_decay=0).
    const RmsPropConfig rc{cfg.learning_rate, 0.99, cfg.rms_prop_eps};
    rms_ = ActorCriticOptimisers<RmsProp>(ac_, rc);
  } else {
    const nn::AdamConfig adam{cfg.learning_rate, 0.9, 0.999, 1e-5};
    adam_ = ActorCriticOptimisers<nn::Adam<float>>(ac_, adam);
  }
  const int n = ac_.buffer.size();
  order_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order_[static_cast<std::size_t>(i)] = i;
  dlogp_.resize(n);
  dvalue_.resize(n);
}

void A2c::step_optimisers() {
  if (cfg_.use_rms_prop)
    rms_.step(ac_);
  else
    adam_.step(ac_);
}

bool A2c::update(Rng&, LearnerMetrics& metrics) {
  if (!ready_) return false;
  ready_ = false;
  GaussianActorCritic& ac = ac_;
  // One gradient step on the whole rollout (SB3 A2C.train: rollout_buffer.get(None)).
  const int n = ac.buffer.size();
  ac.gather(order_.data(), n);
  ac.evaluate_minibatch();
  auto adv = ac.mb_adv.head(n);
  if (cfg_.normalize_advantage && n > 1) {
    const float mean = adv.mean();
    const float std = std::sqrt((adv.array() - mean).square().sum() / static_cast<float>(n - 1));
    adv = (adv.array() - mean) / (std + 1e-8f);
  }
  // policy loss = -mean(A log pi(a|s)) (Mnih et al. 2016, Algorithm S3);
  // value loss = mse(R, V); loss = pg + ent_coef (-H) + vf_coef vf.
  double pg = 0, vf = 0;
  const float vf_scale = static_cast<float>(cfg_.vf_coef) * 2.0f / static_cast<float>(n);
  for (int k = 0; k < n; ++k) {
    pg += -adv(k) * ac.mb_logp(k);
    dlogp_(k) = -adv(k) / static_cast<float>(n);
    const float err = ac.mb_values(k) - ac.mb_returns(k);
    vf += err * err;
    dvalue_(k) = vf_scale * err;
  }
  ac.zero_grad();
  ac.backward_minibatch(dlogp_, dvalue_, -static_cast<float>(cfg_.ent_coef));
  const float grad_norm = ac.clip_grad_norm(static_cast<float>(cfg_.max_grad_norm));
  step_optimisers();
  ++n_updates_;
  ac.buffer.reset();
  metrics.set("policy_loss", pg / n);
  metrics.set("value_loss", vf / n);
  metrics.set("entropy", ac.entropy());
  metrics.set("grad_norm", grad_norm);
  metrics.set("std", std::exp(ac.log_std.mean()));
  metrics.set("n_updates", static_cast<double>(n_updates_));
  return true;
}

void A2c::visit_state(StateVisitor& v) {
  ac_.visit_state(v, "");
  if (cfg_.use_rms_prop)
    rms_.visit_state(v, "rmsprop");
  else
    adam_.visit_state(v, "adam");
  v.value("a2c.n_updates", n_updates_);
  v.value("a2c.ready", ready_);
}

namespace {

std::unique_ptr<Learner> make_a2c(const LearnerConfig& cfg, const LearnerContext& ctx, Rng& rng) {
  const A2cConfig c = a2c_schema().read(cfg.values, "learner");
  const OnPolicyConfig net = rollout_config(c, ctx);
  return std::make_unique<A2c>(c, net, rng);
}

}  // namespace

const Schema<A2cConfig>& a2c_schema() {
  static const Schema<A2cConfig> s = [] {
    using C = A2cConfig;
    Schema<C> t("learner a2c");
    t.number("learning_rate", &C::learning_rate, "", "optimiser step size", 0, 10);
    t.integer("n_steps", &C::n_steps, "steps per env per update", 1, 1e8);
    t.number("gamma", &C::gamma, "", "discount factor", 0, 1);
    t.number("gae_lambda", &C::gae_lambda, "", "GAE lambda (1 = n-step returns)", 0, 1);
    loss_weight_options(t);
    t.boolean("use_rms_prop", &C::use_rms_prop,
              "RMSprop (PyTorch, alpha 0.99) instead of Adam (eps 1e-5)");
    t.number("rms_prop_eps", &C::rms_prop_eps, "", "RMSprop epsilon (outside the sqrt)", 0, 1);
    t.boolean("normalize_advantage", &C::normalize_advantage, "normalise advantages per update");
    t.include(network_schema(), &C::net);
    return t;
  }();
  return s;
}

LearnerSpec a2c_spec() {
  LearnerSpec s;
  s.name = "a2c";
  s.summary = "Advantage actor-critic as SB3 A2C (n-step rollouts, RMSprop)";
  s.source = "Mnih et al. 2016, arXiv:1602.01783; Stable-Baselines3 A2C defaults";
  s.continuous_actions = true;
  s.on_policy = true;
  s.params = a2c_schema().describe();
  s.make = &make_a2c;
  return s;
}

}  // namespace rlx
