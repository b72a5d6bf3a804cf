#include "core/learn/policy_graph.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/learn/learner.hpp"

namespace rlx {

std::optional<PolicyGraph> Learner::policy_graph() const { return std::nullopt; }

std::string to_string(PolicyHead h) {
  switch (h) {
    case PolicyHead::kIdentity:
      return "identity";
    case PolicyHead::kTanh:
      return "tanh";
    case PolicyHead::kClip:
      return "clip";
    case PolicyHead::kArgmax:
      return "argmax";
    case PolicyHead::kGoldenSection:
      return "golden_section";
  }
  return "unknown";
}

int PolicyGraph::obs_dim() const {
  if (layers.empty()) return 0;
  return layers.front().in - (head == PolicyHead::kGoldenSection ? 1 : 0);
}

int PolicyGraph::action_dim() const {
  return head == PolicyHead::kArgmax || head == PolicyHead::kGoldenSection ? 1 : action_rows;
}

PolicyGraph network_policy(const std::string& network, const nn::Mlp<float>& net, PolicyHead head,
                           int action_rows) {
  PolicyGraph g;
  g.network = network;
  g.layers = policy_layers(net);
  g.head = head;
  g.action_rows = action_rows;
  return g;
}

std::vector<PolicyLayer> policy_layers(const nn::Mlp<float>& net) {
  std::vector<PolicyLayer> out;
  for (int l = 0; l < net.num_layers(); ++l) {
    const auto w = net.weight(l);
    PolicyLayer p;
    p.in = static_cast<int>(w.cols());
    p.out = static_cast<int>(w.rows());
    p.weight.resize(static_cast<std::size_t>(p.in) * static_cast<std::size_t>(p.out));
    for (int o = 0; o < p.out; ++o)
      for (int i = 0; i < p.in; ++i)
        p.weight[static_cast<std::size_t>(o) * static_cast<std::size_t>(p.in) +
                 static_cast<std::size_t>(i)] = w(o, i);
    const auto b = net.bias(l);
    p.bias.assign(b.data(), b.data() + b.size());
    p.activation = l + 1 == net.num_layers() ? net.output_activation() : net.hidden_activation();
    out.push_back(std::move(p));
  }
  return out;
}

namespace {

float activate(nn::Activation a, float y) {
  switch (a) {
    case nn::Activation::kLinear:
      return y;
    case nn::Activation::kRelu:
      return y > 0.0f ? y : 0.0f;
    case nn::Activation::kElu:
      return y > 0.0f ? y : static_cast<float>(nn::kEluAlpha) * std::expm1(y);
    case nn::Activation::kSelu:
      return static_cast<float>(nn::kSeluScale) *
             (y > 0.0f ? y : static_cast<float>(nn::kSeluAlpha) * std::expm1(y));
    case nn::Activation::kTanh:
      return std::tanh(y);
    case nn::Activation::kSigmoid:
      return 1.0f / (1.0f + std::exp(-y));
  }
  return y;
}

// The network's output for input x (layers[0].in entries); `a` and `b` are scratch.
const std::vector<float>& forward(const PolicyGraph& g, const std::vector<float>& x,
                                  std::vector<float>& a, std::vector<float>& b) {
  a = x;
  for (const PolicyLayer& l : g.layers) {
    if (static_cast<int>(a.size()) != l.in)
      throw std::invalid_argument("policy graph: a layer of input " + std::to_string(l.in) +
                                  " follows one of output " + std::to_string(a.size()));
    b.assign(static_cast<std::size_t>(l.out), 0.0f);
    for (int o = 0; o < l.out; ++o) {
      const float* w =
          l.weight.data() + static_cast<std::size_t>(o) * static_cast<std::size_t>(l.in);
      float s = 0.0f;
      for (int i = 0; i < l.in; ++i) s += w[i] * a[static_cast<std::size_t>(i)];
      b[static_cast<std::size_t>(o)] =
          activate(l.activation, s + l.bias[static_cast<std::size_t>(o)]);
    }
    std::swap(a, b);
  }
  return a;
}

// learners/dqn_continuous.hpp golden_section_max for one column over [-1, 1].
float golden_section(const PolicyGraph& g, std::vector<float>& x, std::vector<float>& s1,
                     std::vector<float>& s2) {
  constexpr float kInvPhi = 0.61803398874989484820f;
  const float lo = -1.0f, hi = 1.0f, tol = g.golden_tol;
  if (!(hi - lo > tol)) return 0.5f * (lo + hi);
  auto q = [&](float u) {
    x.back() = u;
    return forward(g, x, s1, s2)[0];
  };
  float a = lo, b = hi;
  float c = hi - kInvPhi * (hi - lo), d = lo + kInvPhi * (hi - lo);
  float fc = q(c), fd = q(d);
  float width = hi - lo;
  while (width * kInvPhi > tol) {
    width *= kInvPhi;
    if (fc > fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - kInvPhi * (b - a);
      fc = q(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + kInvPhi * (b - a);
      fd = q(d);
    }
  }
  return fc > fd ? 0.5f * (a + d) : 0.5f * (c + b);
}

}  // namespace

void run_policy_graph(const PolicyGraph& g, const float* obs, float* action) {
  if (g.layers.empty()) throw std::invalid_argument("policy graph: no layers");
  const int n = g.obs_dim();
  std::vector<float> x(static_cast<std::size_t>(g.layers.front().in)), s1, s2;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (g.obs_norm) {
      const PolicyObsNorm& z = *g.obs_norm;
      const double inv = 1.0 / std::sqrt(z.var[k] + z.epsilon);
      x[k] = static_cast<float>(
          std::clamp((static_cast<double>(obs[i]) - z.mean[k]) * inv, -z.clip, z.clip));
    } else {
      x[k] = obs[i];
    }
  }
  if (g.head == PolicyHead::kGoldenSection) {
    action[0] = golden_section(g, x, s1, s2);
    return;
  }
  const std::vector<float>& y = forward(g, x, s1, s2);
  if (g.action_begin < 0 || g.action_rows <= 0 ||
      g.action_begin + g.action_rows > static_cast<int>(y.size()))
    throw std::invalid_argument("policy graph: action rows outside the network's output");
  const float* r = y.data() + g.action_begin;
  switch (g.head) {
    case PolicyHead::kIdentity:
      for (int j = 0; j < g.action_rows; ++j) action[j] = r[j];
      return;
    case PolicyHead::kTanh:
      for (int j = 0; j < g.action_rows; ++j) action[j] = std::tanh(r[j]);
      return;
    case PolicyHead::kClip:
      for (int j = 0; j < g.action_rows; ++j) action[j] = std::min(std::max(r[j], -1.0f), 1.0f);
      return;
    case PolicyHead::kArgmax: {
      int best = 0;
      for (int k = 1; k < g.action_rows; ++k)
        if (r[k] > r[best]) best = k;  // the first maximum, as Eigen's maxCoeff
      action[0] = static_cast<float>(best);
      return;
    }
    case PolicyHead::kGoldenSection:
      return;
  }
}

}  // namespace rlx
