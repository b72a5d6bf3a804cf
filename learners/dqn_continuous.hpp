#pragma once
// DQN in the form of seed 002 (MEUR thesis, section 3.1, Algorithm 2 and section 3.4): ONE
// network Q(s, a) with the action as an extra input and a single linear output. Because the
// action is an input, the greedy action max_a Q(s, a) over the action interval is found by
// golden-section search (002 section 3.4: "stopping criterion of 0.05 for the difference
// between the upper and lower bounds").
//
// Per env step (Algorithm 2, lines 5-8): with probability epsilon a ~ U(-1, 1), else
// a = argmax_a Q(s, a) by golden section; (s, a, r, s', terminal) goes to the replay memory D.
// After every finished episode (line 11), ONE TRAINING STEP (a Keras model.fit call):
//   take the last memory_window experiences of D (002 section 4.1: "2000 training data points
//   for each training step"), form the targets once with the target network Q':
//     a*  = argmax_a' Q'(s', a')                      (line 13, golden section)
//     y   = Q'(s, a) + alpha [r + gamma Q'(s', a*) - Q'(s, a)]   (line 14 with eq. 3.1;
//           gamma Q'(s', a*) is dropped when s' is terminal; a time-limit end bootstraps)
//   then fit Q to y (line 15) for `epochs` epochs in shuffled minibatches of batch_size with
//   Adam and the MAE loss (002 section 3.4), holding out the LAST validation_split of the
//   window as Keras' validation_split does; the validation loss is reported.
// Every target_update_interval training steps, Q' <- Q (lines 17-18).
// Epsilon decays exponentially per episode (section 3.1): eps_k = max(eps_min, eps_0 d^k).
//
// Decisions the thesis leaves open (documented in `rlx list learners dqn_continuous` and
// docs/learners-classic.md):
//  * The tables' "learning rate" (0.1 to 0.9, Tables 4.4, 4.6, 4.10, 4.12) is read as the
//    alpha of eq. 3.1 that Algorithm 2 line 14 applies to form the target: values up to 0.9
//    are not workable Adam step sizes. `learning_rate` is Adam's (Keras default 1e-3).
//  * golden_tol is in the NORMALISED action units of [-1, 1] (a learner does not know the
//    plant's bounds): the thesis's 0.05 N m is golden_tol = 0.05 / tau_max.
//  * Actions are one-dimensional (golden section is a line search); act_dim > 1 is refused.
#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/config/schema.hpp"
#include "core/learn/learner.hpp"
#include "core/learn/policy_graph.hpp"
#include "core/learn/replay_buffer.hpp"
#include "core/nn/loss.hpp"
#include "core/nn/mlp.hpp"
#include "core/nn/optim.hpp"

namespace rlx {

// Golden-section search for the maximum of f over [lo, hi], for a batch of n independent
// one-dimensional problems at once. f(x, y) evaluates every column's f at x(k) into y(k)
// (one network forward per call). The bracket [a, b] shrinks by 1/phi per step, keeping the
// side of the larger interior value, until it is no wider than tol; every column takes the
// same number of evaluations. Returns the midpoints of the final brackets in `best`: for a
// unimodal f the maximiser lies within tol / 2 of it. Scratch is the caller's (no
// allocation once sized).
struct GoldenScratch {
  Eigen::VectorXf a, b, c, d, fc, fd, x, y;
  std::vector<std::uint8_t> moved_down;  // this step kept [a, d]: the new point is c
};
template <typename F>
void golden_section_max(float lo, float hi, float tol, Eigen::Index n, F&& f, GoldenScratch& s,
                        Eigen::VectorXf& best) {
  constexpr float kInvPhi = 0.61803398874989484820f;  // 1 / phi = phi - 1
  best.resize(n);
  if (!(hi - lo > tol)) {
    best.setConstant(0.5f * (lo + hi));
    return;
  }
  s.a.setConstant(n, lo);
  s.b.setConstant(n, hi);
  s.c.setConstant(n, hi - kInvPhi * (hi - lo));
  s.d.setConstant(n, lo + kInvPhi * (hi - lo));
  s.x.resize(n);
  s.y.resize(n);
  s.moved_down.resize(static_cast<std::size_t>(n));
  f(s.c, s.fc);
  f(s.d, s.fd);
  // After a shrink the bracket is [a, d] or [c, b], of width kInvPhi (b - a), the same for
  // every column; the last shrink needs no new evaluation.
  float width = hi - lo;
  while (width * kInvPhi > tol) {
    width *= kInvPhi;
    for (Eigen::Index k = 0; k < n; ++k) {
      const bool down = s.fc(k) > s.fd(k);  // the maximum is in [a, d]
      s.moved_down[static_cast<std::size_t>(k)] = down;
      if (down) {
        s.b(k) = s.d(k);
        s.d(k) = s.c(k);
        s.fd(k) = s.fc(k);
        s.c(k) = s.b(k) - kInvPhi * (s.b(k) - s.a(k));
        s.x(k) = s.c(k);
      } else {  // in [c, b]
        s.a(k) = s.c(k);
        s.c(k) = s.d(k);
        s.fc(k) = s.fd(k);
        s.d(k) = s.a(k) + kInvPhi * (s.b(k) - s.a(k));
        s.x(k) = s.d(k);
      }
    }
    f(s.x, s.y);
    for (Eigen::Index k = 0; k < n; ++k) {
      if (s.moved_down[static_cast<std::size_t>(k)])
        s.fc(k) = s.y(k);
      else
        s.fd(k) = s.y(k);
    }
  }
  for (Eigen::Index k = 0; k < n; ++k)
    best(k) = s.fc(k) > s.fd(k) ? 0.5f * (s.a(k) + s.d(k)) : 0.5f * (s.c(k) + s.b(k));
}

enum class MemorySampling { kLast, kRandom };

struct DqnContinuousConfig {
  std::vector<int> hidden{100, 100};  // Tables 4.6, 4.12: 2 x 100
  nn::Activation activation = nn::Activation::kRelu;
  nn::Init init = nn::Init::kGlorotUniform;  // "Xavier" (Keras' Dense default)
  double learning_rate = 1e-3;               // Adam (Keras default)
  double alpha = 1.0;                        // eq. 3.1's rate in the target
  double gamma = 0.9;                        // Tables 4.6, 4.12
  double epsilon_start = 1.0, epsilon_decay = 0.97, epsilon_min = 0.01;
  long buffer_size = 100000;                               // replay memory D capacity
  int memory_window = 2000;                                // experiences per training step
  MemorySampling memory_sampling = MemorySampling::kLast;  // last window of D, or a random subset
  long learning_starts = 128;                              // experiences in D before the first fit
  long train_every = 0;                                    // 0: once per finished episode (thesis)
  int batch_size = 128, epochs = 100;
  double validation_split = 0.3;
  nn::Loss loss = nn::Loss::kMae;
  int target_update_interval = 1;  // training steps between Q' <- Q
  double golden_tol = 0.05;        // bracket width, normalised action units
  long fit_curves_every = 0;       // 0: off; n: per-epoch losses of every n-th fit
};

// The options in the order of the struct (rlx list learners dqn_continuous).
Schema<DqnContinuousConfig> dqn_continuous_schema();

class DqnContinuous final : public Learner {
 public:
  // ctx: obs_dim and n_envs (one action dimension).
  DqnContinuous(const DqnContinuousConfig& cfg, const LearnerContext& ctx, Rng& rng);

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override;
  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override;
  void observe(const TransitionBatch& batch) override;
  bool update(Rng& rng, LearnerMetrics& metrics) override;
  void visit_state(StateVisitor& v) override;
  std::string name() const override { return "dqn_continuous"; }
  std::optional<PolicyGraph> policy_graph() const override;
  const FitCurves* fit_curves() const override {
    return cfg_.fit_curves_every > 0 ? &curves_ : nullptr;
  }

  // eps_k = max(eps_min, eps_0 decay^k) after k finished episodes.
  double epsilon() const;
  const nn::Mlp<float>& q_network() const { return q_; }
  const nn::Mlp<float>& target_network() const { return target_; }
  std::int64_t train_steps() const { return train_steps_; }
  // Scratch of one golden-section search over a batch of observations: kept apart for acting
  // (one column per env) and for the targets of a fit (memory_window columns), so neither
  // reallocates the other's buffers.
  struct Search {
    GoldenScratch golden;
    Eigen::MatrixXf input;  // (obs_dim + 1) x n: the obs rows, then the trial actions
    nn::Mlp<float>::Workspace ws;
    Eigen::VectorXf best, best_q;
  };
  // argmax_a net(s, a) over [-1, 1] for each column of obs, into s.best; with want_q also
  // net(s, s.best) into s.best_q.
  void argmax(const nn::Mlp<float>& net, const Eigen::Ref<const Eigen::MatrixXf>& obs, Search& s,
              bool want_q) const;

 private:
  // One Keras-style fit on the selected window; returns the losses.
  void train_step(Rng& rng, double& loss, double& val_loss, double& mean_target);
  // The window of D one fit uses, gathered into window_data_ and fit_x_ ([s; a]).
  void select_window(Rng& rng);
  // Targets of Algorithm 2 line 14 into fit_y_; returns their mean.
  double form_targets();
  // Keras fit on fit_x_ -> fit_y_; returns the last epoch's training loss and n_train. With
  // `record`, appends one row per epoch to curves_.
  double fit(Rng& rng, int& n_train, bool record);
  // The loss on the held-out part of the window (samples n_train ..), NaN when there is none.
  double validation_loss(int n_train);

  DqnContinuousConfig cfg_;
  int obs_dim_ = 0;
  nn::Mlp<float> q_, target_;
  nn::Adam<float> opt_;
  ReplayBuffer memory_;              // replay memory D: a ring of buffer_size transitions
  std::int64_t episodes_ = 0;        // finished episodes (the epsilon schedule)
  std::int64_t pending_trains_ = 0;  // training steps due at the next update()
  std::int64_t steps_ = 0;           // env steps observed (all envs)
  std::int64_t train_steps_ = 0;
  // Scratch.
  Search act_search_, fit_search_;
  std::vector<std::uint8_t> explore_;
  // One tape and loss gradient per minibatch shape (full, the epoch's last partial one) and
  // one workspace per forward shape (window, validation part): an Eigen matrix reallocates
  // whenever its shape changes, so sharing them would allocate twice per epoch.
  nn::Mlp<float>::Workspace ws_, ws_val_;
  nn::Mlp<float>::Tape tape_, tape_tail_;
  Eigen::MatrixXf fit_x_, mb_x_, mb_y_, grad_, grad_tail_, grad_val_;
  Eigen::VectorXf fit_y_;
  std::vector<long> window_;
  std::vector<int> order_;
  ReplaySample window_data_;
  FitCurves curves_;  // columns: train_step, epoch, window, loss, val_loss
};

}  // namespace rlx
