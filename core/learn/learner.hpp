#pragma once
// The interface between the training runner (which owns the env loop, docs/architecture.md,
// principle 6) and a learner (learners/): the learner never sees YAML, files or the env itself.
//
// Shapes: a batch holds one column per env (features x n_envs), float. Continuous actions
// are in [-1, 1] per dimension (the env scales them to the plant's input bounds); for a
// discrete action set, row 0 holds the action index.
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/io/tensor_store.hpp"
#include "core/learn/state_visitor.hpp"
#include "core/random/rng.hpp"

namespace rlx {

struct PolicyGraph;  // core/learn/policy_graph.hpp

struct LearnerContext {
  int obs_dim = 0;
  int act_dim = 0;       // continuous: number of action dimensions
  int n_actions = 0;     // > 0: a discrete action set of this size (act_dim is then 1)
  int n_envs = 1;        // envs stepped in lockstep by the runner
  long total_steps = 0;  // training budget in env steps (all envs together), for schedules
  float dt = 0.0f;       // control period [s], for learners written in continuous time
};

// One lockstep transition of every env. For an env whose episode ended at this step,
// next_obs holds the final observation (before the runner resets it); `terminated` means
// a terminal state (no bootstrap), `truncated` a time limit (bootstrap from next_obs).
struct TransitionBatch {
  const Eigen::MatrixXf* obs = nullptr;       // obs_dim x n_envs, before the step
  const Eigen::MatrixXf* actions = nullptr;   // act_dim x n_envs, as act() returned them
  const Eigen::VectorXf* rewards = nullptr;   // n_envs
  const Eigen::MatrixXf* next_obs = nullptr;  // obs_dim x n_envs
  const std::vector<std::uint8_t>* terminated = nullptr;
  const std::vector<std::uint8_t>* truncated = nullptr;
};

// Scalars from an update (losses, entropy coefficient, ...), in a fixed order per learner.
struct LearnerMetrics {
  std::vector<std::pair<std::string, double>> values;
  void set(const std::string& name, double v) {
    for (auto& [n, x] : values)
      if (n == name) {
        x = v;
        return;
      }
    values.emplace_back(name, v);
  }
};

// What a learner records about its own fits beyond the per-update scalars: one row per epoch
// of a recorded fit (dqn_continuous's fit_curves_every, the MAE curves of 002 Figs. 4.2 and
// 4.8). The runner writes it as fit_curves.csv in the seed directory.
struct FitCurves {
  std::vector<std::string> columns;
  std::vector<double> values;  // row-major: columns.size() entries per row
};

class Learner {
 public:
  virtual ~Learner() = default;
  // Exploratory actions for training (one column per env).
  virtual void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) = 0;
  // Deterministic actions for evaluation.
  virtual void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) = 0;
  // A greedy episode starts: a learner whose greedy policy follows the episode (the
  // hierarchical learner's sub-goals) forgets the last one. The default does nothing.
  virtual void begin_greedy_episode() {}
  // Records one lockstep transition of every env.
  virtual void observe(const TransitionBatch& batch) = 0;
  // Runs whatever updates are due after the last observe(); returns true and fills
  // `metrics` when it updated. The runner calls it after every observe().
  virtual bool update(Rng& rng, LearnerMetrics& metrics) = 0;
  // Everything needed to continue training bit for bit (weights, optimiser state, replay or
  // rollout buffers, counters, noise processes), named once: the visitor saves or loads it.
  virtual void visit_state(StateVisitor& v) = 0;
  // Save and load are the same list walked in two directions.
  void save(TensorStore& out) const {
    SaveVisitor s(out);
    const_cast<Learner*>(this)->visit_state(s);  // a SaveVisitor only reads
  }
  void load(const TensorStore& in) {
    LoadVisitor l(in);
    visit_state(l);
  }
  // The registry name ("sac", "ppo", ...). By convention the policy's weights are saved as
  // `actor.<layer>.weight` / `.bias` in PyTorch's [out, in] layout; the rest of the store is
  // training state.
  virtual std::string name() const = 0;
  // The greedy policy as data (layers, observation normalisation, output head) for
  // `rlx export`; nullopt (the default) for a learner without a network policy.
  virtual std::optional<PolicyGraph> policy_graph() const;
  // The recorded fit curves; nullptr (the default) when the learner records none.
  virtual const FitCurves* fit_curves() const { return nullptr; }
};

}  // namespace rlx
