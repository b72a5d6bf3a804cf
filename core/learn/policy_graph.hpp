#pragma once
// A learner's greedy policy (act_greedy) written down as data, so it can be exported and run
// without rlx (results/export/export_c.hpp, results/export/export_npz.hpp; docs/export.md):
//   x   = obs (float), or clip((obs - mean) / sqrt(var + eps), -clip, clip) computed in double
//         and rounded to float (core/learn/running_mean_std.hpp, normalize_obs)
//   y_l = f_l(W_l y_{l-1} + b_l)                (the layers, W as [out, in] row-major)
//   a   = head(y_L[action_begin .. action_begin + action_rows))
// with the heads
//   identity   a = y                              (TD3 / DDPG: the tanh is the last layer's)
//   tanh       a = tanh(y)                        (SAC, a2c_meur, reinforce squash=tanh)
//   clip       a = min(max(y, -1), 1)             (PPO, A2C, reinforce squash=clip)
//   argmax     a = the first index of max_k y_k   (DQN: one Q per discrete action)
//   golden     a = argmax_{u in [-1, 1]} y(obs, u) by golden-section search to `golden_tol`
//              (dqn_continuous: the action is the network's last input, its output one Q)
// The result is the learner's action: in [-1, 1] per dimension for continuous actions, the
// action index for a discrete set. The env's scaling to plant units is not part of it.
#include <optional>
#include <string>
#include <vector>

#include "core/nn/activation.hpp"
#include "core/nn/mlp.hpp"

namespace rlx {

struct PolicyObsNorm {
  std::vector<double> mean, var;  // running statistics (double, as the learner keeps them)
  double clip = 10.0, epsilon = 1e-8;
};

struct PolicyLayer {
  int in = 0, out = 0;
  std::vector<float> weight;  // [out, in] row-major: weight[o * in + i]
  std::vector<float> bias;    // [out]
  nn::Activation activation = nn::Activation::kLinear;
};

enum class PolicyHead { kIdentity, kTanh, kClip, kArgmax, kGoldenSection };

// "identity", "tanh", "clip", "argmax", "golden_section".
std::string to_string(PolicyHead h);

struct PolicyGraph {
  std::string network;  // the checkpoint's tensor prefix of the layers ("actor", "q_net", ...)
  std::optional<PolicyObsNorm> obs_norm;
  std::vector<PolicyLayer> layers;
  PolicyHead head = PolicyHead::kIdentity;
  int action_begin = 0;      // first output row the head reads
  int action_rows = 0;       // rows it reads (argmax: the number of discrete actions)
  float golden_tol = 0.05f;  // kGoldenSection: final bracket width (normalised units)

  int obs_dim() const;     // the network's input minus the searched action for kGoldenSection
  int action_dim() const;  // 1 for argmax and golden, else action_rows
};

// The layers of `net` (its hidden and output activations), weights transposed to row-major.
std::vector<PolicyLayer> policy_layers(const nn::Mlp<float>& net);

// The greedy policy of a learner whose act_greedy is `head` on the first `action_rows` outputs
// of one network, stored in the checkpoint as `network`.<layer>.
PolicyGraph network_policy(const std::string& network, const nn::Mlp<float>& net, PolicyHead head,
                           int action_rows);

// The graph evaluated in plain float loops, the same operations the exported C performs (a
// reference for tests and a description of the numerics): obs (obs_dim) -> action
// (action_dim; the index as a float for argmax). Throws std::invalid_argument for a graph
// whose shapes do not chain.
void run_policy_graph(const PolicyGraph& g, const float* obs, float* action);

}  // namespace rlx
