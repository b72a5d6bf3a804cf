// LSPI (Lagoudakis & Parr 2003, Figures 5 and 8), one file top to bottom.
//   Features: phi(s, a) in R^{K m}, zero except block a, which holds [rbf(s); 1] (m = n_rbf + 1;
//   the bias is optional). Q_w(s, a) = w . phi(s, a); pi_w(s) = argmax_a Q_w(s, a) (ties: the
//   lowest index).
//   LSTD-Q (L&P eq. 10-11, Fig. 5) on the sample set D = {(s, a, r, s', terminal)}:
//     A = sum_D phi(s, a) (phi(s, a) - gamma phi(s', pi(s')))^T   (no phi(s', .) if terminal)
//     b = sum_D phi(s, a) r
//     w = (A + ridge I)^{-1} b
//   LSPI (Fig. 8): repeat LSTD-Q with pi = pi_{w_old} until ||w - w_old||_2 < tolerance or
//   max_iterations solves.
// Online wrapper (the runner calls update() after every observe()): samples are collected
// with an epsilon-greedy policy (epsilon = 1: L&P's uniformly random samples; before the
// first solve always uniform) into a ring buffer; every samples_per_iteration new samples a
// full LSPI run over the whole buffer starts from the current w.
#include "learners/lspi.hpp"

#include <Eigen/LU>
#include <cmath>
#include <vector>

#include "core/config_error.hpp"
#include "learners/specs.hpp"

namespace rlx {
namespace {

using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;

class Lspi final : public Learner {
 public:
  Lspi(const LspiConfig& cfg, const LearnerContext& ctx)
      : cfg_(cfg), ctx_(ctx), rbf_(cfg.rbf, ctx.obs_dim) {
    n_rbf_ = rbf_.size();
    m_ = n_rbf_ + (cfg.bias ? 1 : 0);
    k_ = ctx.n_actions * m_;
    w_ = Vec::Zero(k_);
    const auto cap = static_cast<Eigen::Index>(cfg.buffer_size);
    obs_ = Eigen::MatrixXf::Zero(ctx.obs_dim, cap);
    next_obs_ = Eigen::MatrixXf::Zero(ctx.obs_dim, cap);
    actions_.assign(static_cast<std::size_t>(cap), 0);
    rewards_.assign(static_cast<std::size_t>(cap), 0.0f);
    terminal_.assign(static_cast<std::size_t>(cap), 0);
    phi_ = Vec::Zero(n_rbf_);
    x_ = Vec::Zero(m_);
    x_next_ = Vec::Zero(m_);
    A_ = Mat::Zero(k_, k_);
    b_ = Vec::Zero(k_);
  }

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    actions.resize(1, obs.cols());
    for (Eigen::Index j = 0; j < obs.cols(); ++j) {
      int a;
      if (n_solves_ == 0 || rng.uniform01() < cfg_.epsilon)
        a = static_cast<int>(rng.uniform_index(static_cast<std::uint64_t>(ctx_.n_actions)));
      else
        a = greedy(obs.col(j).data());
      actions(0, j) = static_cast<float>(a);
    }
  }

  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    actions.resize(1, obs.cols());
    for (Eigen::Index j = 0; j < obs.cols(); ++j)
      actions(0, j) = static_cast<float>(greedy(obs.col(j).data()));
  }

  void observe(const TransitionBatch& b) override {
    for (Eigen::Index j = 0; j < b.obs->cols(); ++j) {
      const auto k = static_cast<std::size_t>(pos_);
      obs_.col(pos_) = b.obs->col(j);
      next_obs_.col(pos_) = b.next_obs->col(j);
      actions_[k] = static_cast<int>(std::lround((*b.actions)(0, j)));
      rewards_[k] = (*b.rewards)(j);
      // Truncation bootstraps from s' (a time limit is not a terminal state).
      terminal_[k] = (*b.terminated)[static_cast<std::size_t>(j)];
      if (++pos_ == cfg_.buffer_size) {
        pos_ = 0;
        full_ = true;
      }
      ++new_samples_;
    }
  }

  bool update(Rng& /*rng*/, LearnerMetrics& metrics) override {
    if (new_samples_ < cfg_.samples_per_iteration) return false;
    new_samples_ = 0;
    // LSPI (L&P Fig. 8) from the current weights.
    double change = 0.0;
    long it = 0;
    while (it < cfg_.max_iterations) {
      ++it;
      lstdq();
      change = (w_new_ - w_).norm();
      w_ = w_new_;
      if (change < cfg_.tolerance) break;
    }
    ++n_solves_;
    metrics.set("iterations", static_cast<double>(it));
    metrics.set("weight_change", change);
    metrics.set("samples", static_cast<double>(size()));
    metrics.set("n_solves", static_cast<double>(n_solves_));
    return true;
  }

  void visit_state(StateVisitor& v) override {
    // The policy: one row of weights per action, [out = n_actions, in = m] like a layer.
    v.f64("q.weight", w_.data(), {ctx_.n_actions, m_});
    std::int64_t pos = pos_;
    v.value("samples.pos", pos);
    v.value("samples.full", full_);
    if (v.loading() && (pos < 0 || pos >= cfg_.buffer_size))
      throw std::runtime_error("checkpoint tensor 'samples.pos' is outside the buffer");
    pos_ = static_cast<long>(pos);
    visit_samples(v);
    v.value("counters.new_samples", new_samples_);
    v.value("counters.n_solves", n_solves_);
  }

  std::string name() const override { return "lspi"; }

 private:
  long size() const { return full_ ? cfg_.buffer_size : pos_; }

  // The filled part of the ring, in slot order (obs_ is column-major, so its first n columns
  // are the row-major [n, obs_dim] tensor).
  void visit_samples(StateVisitor& v) {
    const std::int64_t n = size();
    v.f32("samples.obs", obs_.data(), {n, ctx_.obs_dim});
    v.f32("samples.next_obs", next_obs_.data(), {n, ctx_.obs_dim});
    std::vector<std::int64_t> a(actions_.begin(), actions_.begin() + n);
    v.i64("samples.actions", a.data(), {n});
    v.f32("samples.rewards", rewards_.data(), {n});
    std::vector<std::int64_t> t(terminal_.begin(), terminal_.begin() + n);
    v.i64("samples.terminal", t.data(), {n});
    if (!v.loading()) return;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i] < 0 || a[i] >= ctx_.n_actions)
        throw std::runtime_error("checkpoint tensor 'samples.actions' holds an invalid action");
      actions_[i] = static_cast<int>(a[i]);
      terminal_[i] = static_cast<std::uint8_t>(t[i] != 0);
    }
  }

  // [rbf(s); 1] into x.
  void features(const float* s, Vec& x) const {
    rbf_.compute(s, phi_);
    x.head(n_rbf_) = phi_;
    if (cfg_.bias) x(n_rbf_) = 1.0;
  }

  int argmax_q(const Vec& x) const {
    int best = 0;
    double qbest = w_.segment(0, m_).dot(x);
    for (int a = 1; a < ctx_.n_actions; ++a) {
      const double q = w_.segment(static_cast<Eigen::Index>(a) * m_, m_).dot(x);
      if (q > qbest) {
        qbest = q;
        best = a;
      }
    }
    return best;
  }

  int greedy(const float* s) const {
    features(s, x_);
    return argmax_q(x_);
  }

  // One LSTD-Q solve for the policy pi_{w_} over every stored sample into w_new_.
  void lstdq() {
    A_.setZero();
    b_.setZero();
    const long n = size();
    for (long i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      features(obs_.col(i).data(), x_);
      const Eigen::Index ra = static_cast<Eigen::Index>(actions_[k]) * m_;
      A_.block(ra, ra, m_, m_).noalias() += x_ * x_.transpose();
      b_.segment(ra, m_) += static_cast<double>(rewards_[k]) * x_;
      if (!terminal_[k]) {
        features(next_obs_.col(i).data(), x_next_);
        const Eigen::Index rn = static_cast<Eigen::Index>(argmax_q(x_next_)) * m_;
        A_.block(ra, rn, m_, m_).noalias() -= (cfg_.gamma * x_) * x_next_.transpose();
      }
    }
    A_.diagonal().array() += cfg_.ridge;
    w_new_ = A_.partialPivLu().solve(b_);
  }

  LspiConfig cfg_;
  LearnerContext ctx_;
  RbfFeatures rbf_;
  int n_rbf_ = 0, m_ = 0, k_ = 0;
  Vec w_, w_new_;
  // Sample ring buffer.
  Eigen::MatrixXf obs_, next_obs_;
  std::vector<int> actions_;
  std::vector<float> rewards_;
  std::vector<std::uint8_t> terminal_;
  long pos_ = 0;
  bool full_ = false;
  long new_samples_ = 0;
  std::int64_t n_solves_ = 0;
  // Scratch.
  mutable Vec phi_, x_;
  Vec x_next_;
  Mat A_;
  Vec b_;
};

std::unique_ptr<Learner> make_lspi(const LearnerConfig& cfg, const LearnerContext& ctx,
                                   Rng& /*rng*/) {
  LspiConfig c = lspi_schema().read(cfg.values, "learner");
  if (ctx.n_actions < 1)
    throw ConfigError("env.actions", "lspi needs a discrete action set (env.actions)");
  c.rbf = rbf_config(c.grid, ctx.obs_dim);
  return make_lspi_learner(c, ctx);
}

}  // namespace

std::unique_ptr<Learner> make_lspi_learner(const LspiConfig& cfg, const LearnerContext& ctx) {
  return std::make_unique<Lspi>(cfg, ctx);
}

const Schema<LspiConfig>& lspi_schema() {
  static const Schema<LspiConfig> s = [] {
    using C = LspiConfig;
    Schema<C> t("learner lspi");
    t.include(rbf_schema(), &C::grid);
    t.default_for("rbf_normalize", "false");
    t.number("gamma", &C::gamma, "", "discount factor per step", 0, 1);
    t.integer("samples_per_iteration", &C::samples_per_iteration,
              "new samples collected between two LSPI runs", 1, 1e9);
    t.integer("buffer_size", &C::buffer_size, "samples kept for LSTD-Q (oldest dropped)", 1, 1e9);
    t.integer("max_iterations", &C::max_iterations, "LSTD-Q solves per LSPI run at most", 1, 1e6);
    t.number("tolerance", &C::tolerance, "", "stop when ||w - w_old||_2 < tolerance", 0, 1e9);
    t.number("ridge", &C::ridge, "", "regularisation: solve (A + ridge I) w = b", 0, 1e9);
    t.number("epsilon", &C::epsilon, "",
             "exploration while collecting: uniform action with this probability (always "
             "uniform before the first solve)",
             0, 1);
    t.boolean("bias", &C::bias, "a constant feature in every action block");
    return t;
  }();
  return s;
}

LearnerSpec lspi_spec() {
  LearnerSpec s;
  s.name = "lspi";
  s.summary = "Least-squares policy iteration: LSTD-Q on RBF features x discrete actions";
  s.source = "Lagoudakis & Parr 2003, JMLR 4 (seed 000 slide 20)";
  s.continuous_actions = false;
  s.on_policy = false;
  s.params = lspi_schema().describe();
  s.make = &make_lspi;
  return s;
}

}  // namespace rlx
