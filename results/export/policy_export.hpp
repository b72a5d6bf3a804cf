#pragma once
// What `rlx export` writes, gathered from a checkpoint: the learner's greedy policy as data
// (core/learn/policy_graph.hpp) plus the env's side of acting, i.e. how a learner action
// becomes the plant input (Env::action_to_input, then the clip to the input bounds that
// Env::step_input applies), and the names and units a deployment needs.
#include <stdexcept>
#include <string>
#include <vector>

#include "core/learn/policy_graph.hpp"

namespace rlx {

// A learner whose greedy policy is not a network (tabular, RBF, LSPI).
class ExportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ExportedChannel {
  std::string name, unit;
  double lo = 0, hi = 0;  // plant bounds (inputs: the clip; infinite where unbounded)
};

struct ExportedPolicy {
  PolicyGraph graph;
  std::string scenario_name, learner, checkpoint;
  long trained_steps = 0;
  std::vector<std::string> obs_names;  // the env.observe formulas (or the state names)
  std::vector<std::string> obs_units;  // the state's unit where a formula is a bare state
  std::vector<ExportedChannel> inputs;
  // Continuous actions: a in [-1, 1] becomes lo + (a + 1) (hi - lo) / 2 when true (and both
  // bounds are finite), else a is the input itself; then u = clip(u, lo, hi).
  bool normalize_actions = true;
  // Discrete action sets (env.actions): row k is the input vector of action index k.
  std::vector<std::vector<double>> discrete_actions;
};

// The input channels as parallel columns (in the order of ExportedPolicy::inputs), the form
// both the C and the npz writer list them in.
struct ChannelColumns {
  std::vector<std::string> names, units;
  std::vector<double> lo, hi;
};
ChannelColumns channel_columns(const std::vector<ExportedChannel>& channels);

// The learners with a network policy (sorted), for messages.
std::string exportable_learners();

// Reads the checkpoint, rebuilds its env and learner (as rlx eval does) and describes the
// policy. Throws CheckpointError / ScenarioError for an unreadable checkpoint and
// ExportError for a learner without a network policy.
ExportedPolicy load_exported_policy(const std::string& checkpoint);

}  // namespace rlx
