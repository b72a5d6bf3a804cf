// Doya's (2000) continuous actor-critic on a normalised Gaussian RBF grid, one file top to
// bottom. Continuous time (Doya eqs. 4-5, 11, 16): V(s) = w . phi(s), discount time constant
// tau, TD error delta(t) = r(t) - V(t) / tau + dV/dt. Doya's backward-Euler discretisation
// (his eq. 13-14 with step dt) is, multiplied by dt,
//   delta = r dt + gamma V(s') - V(s),      gamma = 1 - dt / tau,
// i.e. discrete TD on the reward r dt, so V keeps Doya's units (V ~ tau r for a constant r)
// and delta / dt is Doya's delta(t). Critic, with an accumulating eligibility trace:
//   e <- gamma lambda e + phi(s);   w <- w + alpha_c delta e
// (Doya's trace time constant kappa gives gamma lambda = 1 - dt / kappa.)
// Actor (Doya eqs. 37-38, slide 12): u = u_max f(theta . phi(s) + sigma n), f = tanh (or
// Doya's (2/pi) atan(pi x / 2)), n white N(0, 1) or low-pass filtered with time constant
// noise_tau (unit stationary variance); the env scales f in [-1, 1] to the torque bounds.
// The actor climbs the TD error along the perturbation that was applied:
//   theta <- theta + alpha_a delta (sigma n) phi(s)^T       (or along a trace of (sigma n) phi)
// Terminal states bootstrap with V(s') = 0, truncated ones from V(s'); traces and the noise
// filter restart at every episode end.
#include "learners/td_rbf.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/config_error.hpp"
#include "learners/specs.hpp"

namespace rlx {
namespace {

using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;

class TdRbf final : public Learner {
 public:
  TdRbf(const TdRbfConfig& cfg, const LearnerContext& ctx)
      : cfg_(cfg), ctx_(ctx), rbf_(cfg.rbf, ctx.obs_dim) {
    if (!(ctx.dt > 0.0f))
      throw std::invalid_argument("td_rbf needs the control period (LearnerContext::dt > 0)");
    dt_ = static_cast<double>(ctx.dt);
    gamma_ = 1.0 - dt_ / cfg.tau;
    if (!(gamma_ > 0.0 && gamma_ < 1.0))
      throw ConfigError("learner.tau", "tau must exceed the control period dt");
    rho_ = cfg.noise_tau > 0.0 ? std::exp(-dt_ / cfg.noise_tau) : 0.0;
    const int nf = rbf_.size(), na = ctx.act_dim, ne = ctx.n_envs;
    w_ = Vec::Zero(nf);
    theta_ = Mat::Zero(na, nf);
    trace_c_ = Mat::Zero(nf, ne);
    trace_a_ = Mat::Zero(static_cast<Eigen::Index>(na) * nf, ne);
    noise_ = Mat::Zero(na, ne);
    eps_ = Mat::Zero(na, ne);
    fresh_.assign(static_cast<std::size_t>(ne), 1);
    phi_ = Vec::Zero(nf);
    phi_next_ = Vec::Zero(nf);
    pre_ = Vec::Zero(na);
    obs_ = Eigen::MatrixXf::Zero(ctx.obs_dim, ne);
    next_obs_ = Eigen::MatrixXf::Zero(ctx.obs_dim, ne);
    rewards_ = Eigen::VectorXf::Zero(ne);
    terminated_.assign(static_cast<std::size_t>(ne), 0);
    truncated_.assign(static_cast<std::size_t>(ne), 0);
  }

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    actions.resize(ctx_.act_dim, obs.cols());
    const double innov = std::sqrt(1.0 - rho_ * rho_);
    for (Eigen::Index j = 0; j < obs.cols(); ++j) {
      rbf_.compute(obs.col(j).data(), phi_);
      const double sigma = noise_sigma(w_.dot(phi_));
      auto& fresh = fresh_[static_cast<std::size_t>(j)];
      for (int i = 0; i < ctx_.act_dim; ++i) {
        // AR(1) = exact discretisation of Doya's filtered noise tau_n dn/dt = -n + N(t);
        // a fresh episode draws from the stationary N(0, 1).
        const double xi = rng.normal();
        noise_(i, j) = fresh ? xi : rho_ * noise_(i, j) + innov * xi;
        eps_(i, j) = sigma * noise_(i, j);
      }
      fresh = 0;
      pre_.noalias() = theta_ * phi_;
      for (int i = 0; i < ctx_.act_dim; ++i)
        actions(i, j) = static_cast<float>(squash(pre_(i) + eps_(i, j)));
    }
  }

  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    actions.resize(ctx_.act_dim, obs.cols());
    for (Eigen::Index j = 0; j < obs.cols(); ++j) {
      rbf_.compute(obs.col(j).data(), phi_);
      pre_.noalias() = theta_ * phi_;
      for (int i = 0; i < ctx_.act_dim; ++i) actions(i, j) = static_cast<float>(squash(pre_(i)));
    }
  }

  void observe(const TransitionBatch& b) override {
    obs_ = *b.obs;
    next_obs_ = *b.next_obs;
    rewards_ = *b.rewards;
    terminated_ = *b.terminated;
    truncated_ = *b.truncated;
    pending_ = true;
  }

  bool update(Rng& /*rng*/, LearnerMetrics& metrics) override {
    if (!pending_) return false;
    pending_ = false;
    const double gl = gamma_ * cfg_.lambda;
    const int nf = rbf_.size();
    double delta_sum = 0.0, value_sum = 0.0;
    for (Eigen::Index j = 0; j < obs_.cols(); ++j) {
      const auto k = static_cast<std::size_t>(j);
      rbf_.compute(obs_.col(j).data(), phi_);
      const double v = w_.dot(phi_);
      double v_next = 0.0;
      if (!terminated_[k]) {
        rbf_.compute(next_obs_.col(j).data(), phi_next_);
        v_next = w_.dot(phi_next_);
      }
      const double delta = static_cast<double>(rewards_(j)) * dt_ + gamma_ * v_next - v;
      // Critic: TD(lambda) with an accumulating trace.
      auto ec = trace_c_.col(j);
      ec = gl * ec + phi_;
      w_ += (cfg_.critic_lr * delta) * ec;
      // Actor: reinforce the applied perturbation in proportion to the TD error.
      if (cfg_.actor_trace) {
        auto ea = trace_a_.col(j);
        for (int i = 0; i < ctx_.act_dim; ++i) {
          auto seg = ea.segment(static_cast<Eigen::Index>(i) * nf, nf);
          seg = gl * seg + eps_(i, j) * phi_;
          theta_.row(i) += (cfg_.actor_lr * delta) * seg.transpose();
        }
      } else {
        for (int i = 0; i < ctx_.act_dim; ++i)
          theta_.row(i) += (cfg_.actor_lr * delta * eps_(i, j)) * phi_.transpose();
      }
      if (terminated_[k] || truncated_[k]) {
        trace_c_.col(j).setZero();
        trace_a_.col(j).setZero();
        fresh_[k] = 1;
        ++episodes_;
      }
      delta_sum += delta;
      value_sum += v;
    }
    ++n_updates_;
    const double n = static_cast<double>(obs_.cols());
    metrics.set("td_error", delta_sum / n / dt_);  // Doya's delta(t), per unit time
    metrics.set("value", value_sum / n);
    metrics.set("n_updates", static_cast<double>(n_updates_));
    return true;
  }

  void visit_state(StateVisitor& v) override {
    const std::int64_t nf = rbf_.size(), na = ctx_.act_dim, ne = ctx_.n_envs;
    // Eigen is column-major: theta_ (na x nf) is stored transposed to keep [out, in] rows.
    Mat theta_rm = theta_.transpose();
    v.f64("actor.weight", theta_rm.data(), {na, nf});
    if (v.loading()) theta_ = theta_rm.transpose();
    v.f64("critic.weight", w_.data(), {1, nf});
    v.f64("trace.critic", trace_c_.data(), {ne, nf});
    v.f64("trace.actor", trace_a_.data(), {ne, na * nf});
    v.f64("noise.state", noise_.data(), {ne, na});
    v.f64("noise.eps", eps_.data(), {ne, na});
    std::vector<std::int64_t> fresh(fresh_.begin(), fresh_.end());
    v.i64("noise.fresh", fresh.data(), {ne});
    v.value("counters.n_updates", n_updates_);
    v.value("counters.episodes", episodes_);
    // A transition observed but not yet learned from (a checkpoint between observe and
    // update): kept so the continuation is exact.
    v.value("pending.flag", pending_);
    v.f32("pending.obs", obs_.data(), {ne, ctx_.obs_dim});
    v.f32("pending.next_obs", next_obs_.data(), {ne, ctx_.obs_dim});
    v.f32("pending.rewards", rewards_.data(), {ne});
    std::vector<std::int64_t> flags;
    for (std::size_t k = 0; k < terminated_.size(); ++k)
      flags.push_back(terminated_[k] + 2 * truncated_[k]);
    v.i64("pending.flags", flags.data(), {ne});
    if (!v.loading()) return;
    for (std::size_t k = 0; k < fresh_.size(); ++k) {
      fresh_[k] = static_cast<std::uint8_t>(fresh[k]);
      terminated_[k] = static_cast<std::uint8_t>(flags[k] & 1);
      truncated_[k] = static_cast<std::uint8_t>((flags[k] >> 1) & 1);
    }
  }

  std::string name() const override { return "td_rbf"; }

 private:
  // Doya eq. (40): exploration fades as the value approaches its maximum V1.
  double noise_sigma(double v) const {
    if (!cfg_.noise_value_scaled) return cfg_.noise_sigma;
    const double x = (cfg_.noise_v1 - v) / (cfg_.noise_v1 - cfg_.noise_v0);
    return cfg_.noise_sigma * std::min(1.0, std::max(0.0, x));
  }
  double squash(double x) const {
    if (cfg_.squash == TdRbfSquash::kAtan)
      return 2.0 / std::numbers::pi * std::atan(std::numbers::pi / 2.0 * x);
    return std::tanh(x);
  }

  TdRbfConfig cfg_;
  LearnerContext ctx_;
  RbfFeatures rbf_;
  double dt_ = 0.0, gamma_ = 0.0, rho_ = 0.0;
  Vec w_;        // critic weights
  Mat theta_;    // actor weights, act_dim x n_features
  Mat trace_c_;  // critic trace per env
  Mat trace_a_;  // actor trace per env (act_dim blocks of n_features)
  Mat noise_;    // unit noise n per env (filter state)
  Mat eps_;      // applied perturbation sigma n of the last act()
  std::vector<std::uint8_t> fresh_;
  std::int64_t n_updates_ = 0, episodes_ = 0;
  // The last observed transition, consumed by update().
  bool pending_ = false;
  Eigen::MatrixXf obs_, next_obs_;
  Eigen::VectorXf rewards_;
  std::vector<std::uint8_t> terminated_, truncated_;
  // Scratch.
  Vec phi_, phi_next_, pre_;
};

std::unique_ptr<Learner> make_td_rbf(const LearnerConfig& cfg, const LearnerContext& ctx,
                                     Rng& /*rng*/) {
  TdRbfConfig c = td_rbf_schema().read(cfg.values, "learner");
  if (ctx.n_actions > 0)
    throw ConfigError("env.actions", "td_rbf has a continuous actor; remove env.actions");
  c.rbf = rbf_config(c.grid, ctx.obs_dim);
  if (c.noise_value_scaled && !(c.noise_v1 > c.noise_v0))
    throw ConfigError("learner.noise_v1", "noise_v1 must exceed noise_v0");
  return make_td_rbf_learner(c, ctx);
}

}  // namespace

std::unique_ptr<Learner> make_td_rbf_learner(const TdRbfConfig& cfg, const LearnerContext& ctx) {
  return std::make_unique<TdRbf>(cfg, ctx);
}

const Schema<TdRbfConfig>& td_rbf_schema() {
  static const Schema<TdRbfConfig> s = [] {
    using C = TdRbfConfig;
    Schema<C> t("learner td_rbf");
    t.include(rbf_schema(), &C::grid);
    t.default_for("rbf_normalize", "true");
    t.number("tau", &C::tau, "s", "discount time constant; gamma = 1 - dt / tau (Doya 2000)", 1e-9,
             1e9);
    t.number("lambda", &C::lambda, "",
             "eligibility trace decay per step, 0 = TD(0) (Doya's kappa: gamma lambda = 1 - dt / "
             "kappa)",
             0, 1);
    t.number("critic_learning_rate", &C::critic_lr, "", "alpha_c: w += alpha_c delta e", 0, 1e6);
    t.number("actor_learning_rate", &C::actor_lr, "",
             "alpha_a: theta += alpha_a delta (sigma n) phi", 0, 1e6);
    t.boolean("actor_trace", &C::actor_trace, "use an eligibility trace for the actor update too");
    t.number("noise_sigma", &C::noise_sigma, "",
             "sigma_0: std of the exploration noise before the squashing", 0, 1e6);
    t.number("noise_tau", &C::noise_tau, "s",
             "time constant of Doya's low-pass filtered noise; 0 = white Gaussian", 0, 1e6);
    t.boolean("noise_value_scaled", &C::noise_value_scaled,
              "Doya eq. 40: sigma = sigma_0 min(1, max(0, (V1 - V) / (V1 - V0)))");
    t.number("noise_v0", &C::noise_v0, "", "V0 of the value-scaled noise");
    t.number("noise_v1", &C::noise_v1, "", "V1 of the value-scaled noise");
    t.choice("squash", &C::squash, {{"tanh", TdRbfSquash::kTanh}, {"atan", TdRbfSquash::kAtan}},
             "actor squashing f: tanh or atan (Doya: (2/pi) atan(pi x/2))");
    return t;
  }();
  return s;
}

LearnerSpec td_rbf_spec() {
  LearnerSpec s;
  s.name = "td_rbf";
  s.summary =
      "Doya's continuous actor-critic: TD(lambda) critic and perturbation actor on normalised "
      "Gaussian RBFs";
  s.source = "Doya 2000, Neural Computation 12(1) (seed 000 slides 6-7, 12)";
  s.continuous_actions = true;
  s.on_policy = true;  // learns online from the current policy; n_envs > 1 shares the weights
  s.updates_every = 100;  // an update at (nearly) every env step
  s.params = td_rbf_schema().describe();
  s.make = &make_td_rbf;
  return s;
}

}  // namespace rlx
