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

  void save(TensorStore& out) const override {
    const std::int64_t n = size();
    // The policy: one row of weights per action, [out = n_actions, in = m] like a layer.
    out.put_f64("q.weight", w_.data(), {ctx_.n_actions, m_});
    Eigen::MatrixXf o = obs_.leftCols(n), no = next_obs_.leftCols(n);
    out.put_f32("samples.obs", o.data(), {n, ctx_.obs_dim});
    out.put_f32("samples.next_obs", no.data(), {n, ctx_.obs_dim});
    std::vector<std::int64_t> a(actions_.begin(), actions_.begin() + n);
    out.put_i64("samples.actions", a.data(), {n});
    out.put_f32("samples.rewards", rewards_.data(), {n});
    std::vector<std::int64_t> t(terminal_.begin(), terminal_.begin() + n);
    out.put_i64("samples.terminal", t.data(), {n});
    out.put_int("samples.pos", pos_);
    out.put_int("samples.full", full_ ? 1 : 0);
    out.put_int("counters.new_samples", new_samples_);
    out.put_int("counters.n_solves", n_solves_);
  }

  void load(const TensorStore& in) override {
    in.get_f64("q.weight", w_.data(), static_cast<std::size_t>(k_));
    pos_ = in.get_int("samples.pos");
    full_ = in.get_int("samples.full") != 0;
    if (pos_ < 0 || pos_ >= cfg_.buffer_size)
      throw std::runtime_error("checkpoint tensor 'samples.pos' is outside the buffer");
    const auto n = static_cast<std::size_t>(size());
    const auto od = static_cast<std::size_t>(ctx_.obs_dim);
    in.get_f32("samples.obs", obs_.data(), n * od);
    in.get_f32("samples.next_obs", next_obs_.data(), n * od);
    std::vector<std::int64_t> v(n);
    in.get_i64("samples.actions", v.data(), n);
    for (std::size_t i = 0; i < n; ++i) {
      if (v[i] < 0 || v[i] >= ctx_.n_actions)
        throw std::runtime_error("checkpoint tensor 'samples.actions' holds an invalid action");
      actions_[i] = static_cast<int>(v[i]);
    }
    in.get_f32("samples.rewards", rewards_.data(), n);
    in.get_i64("samples.terminal", v.data(), n);
    for (std::size_t i = 0; i < n; ++i) terminal_[i] = static_cast<std::uint8_t>(v[i] != 0);
    new_samples_ = in.get_int("counters.new_samples");
    n_solves_ = in.get_int("counters.n_solves");
  }

  std::string name() const override { return "lspi"; }

 private:
  long size() const { return full_ ? cfg_.buffer_size : pos_; }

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
  const LearnerSpec spec = lspi_spec();
  HyperParams hp(cfg, spec);
  if (ctx.n_actions < 1)
    throw ConfigError("env.actions", "lspi needs a discrete action set (env.actions)");
  LspiConfig c;
  c.rbf = read_rbf(hp, ctx.obs_dim);
  c.gamma = hp.number("gamma");
  c.samples_per_iteration = hp.integer("samples_per_iteration");
  c.buffer_size = hp.integer("buffer_size");
  c.max_iterations = hp.integer("max_iterations");
  c.tolerance = hp.number("tolerance");
  c.ridge = hp.number("ridge");
  c.epsilon = hp.number("epsilon");
  c.bias = hp.boolean("bias");
  return make_lspi_learner(c, ctx);
}

}  // namespace

std::unique_ptr<Learner> make_lspi_learner(const LspiConfig& cfg, const LearnerContext& ctx) {
  return std::make_unique<Lspi>(cfg, ctx);
}

LearnerSpec lspi_spec() {
  using K = HyperParam::Kind;
  LearnerSpec s;
  s.name = "lspi";
  s.summary = "Least-squares policy iteration: LSTD-Q on RBF features x discrete actions";
  s.source = "Lagoudakis & Parr 2003, JMLR 4 (seed 000 slide 20)";
  s.continuous_actions = false;
  s.on_policy = false;
  s.params = rbf_params(false);
  s.params.push_back({"gamma", K::number, "0.95", "discount factor per step", 0, 1});
  s.params.push_back({"samples_per_iteration", K::integer, "5000",
                      "new samples collected between two LSPI runs", 1, 1e9});
  s.params.push_back(
      {"buffer_size", K::integer, "100000", "samples kept for LSTD-Q (oldest dropped)", 1, 1e9});
  s.params.push_back(
      {"max_iterations", K::integer, "20", "LSTD-Q solves per LSPI run at most", 1, 1e6});
  s.params.push_back(
      {"tolerance", K::number, "1e-4", "stop when ||w - w_old||_2 < tolerance", 0, 1e9});
  s.params.push_back(
      {"ridge", K::number, "0.01", "regularisation: solve (A + ridge I) w = b", 0, 1e9});
  s.params.push_back({"epsilon", K::number, "1",
                      "exploration while collecting: uniform action with this probability "
                      "(always uniform before the first solve)",
                      0, 1});
  s.params.push_back({"bias", K::boolean, "true", "a constant feature in every action block"});
  s.make = &make_lspi;
  return s;
}

}  // namespace rlx
