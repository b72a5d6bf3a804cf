#pragma once
// The hierarchical learner's lower-level module (learners/hierarchical.cpp): one Doya (2000)
// continuous actor-critic on its own on-demand NGnet, V(x) = w . b(x) and A(x) = W b(x), and
// the cache that lets act() and update() of one step share a module's features.
#include <cstddef>
#include <utility>
#include <vector>

#include "learners/ngnet.hpp"

namespace rlx::hierarchical_detail {

// One continuous actor-critic of the lower level.
struct Module {
  AllocatingNgnet net;
  std::vector<double> w;      // critic weights, one per unit
  std::vector<double> actor;  // actor weights, unit-major: J per unit
  std::vector<double> trace;  // critic eligibility, one per unit
  Module(std::vector<double> widths, double a_min, int max_units)
      : net(std::move(widths), a_min, max_units) {}

  double value(const std::vector<double>& b) const {
    double v = 0.0;
    for (std::size_t k = 0; k < b.size(); ++k) v += w[k] * b[k];
    return v;
  }
  void action_pre(const std::vector<double>& b, int joints, double* pre) const {
    for (int j = 0; j < joints; ++j) pre[j] = 0.0;
    for (std::size_t k = 0; k < b.size(); ++k)
      for (int j = 0; j < joints; ++j)
        pre[j] += actor[k * static_cast<std::size_t>(joints) + static_cast<std::size_t>(j)] * b[k];
  }
  // A new unit at x with the module's current V(x) and A(x) (features b at x) as weights.
  void add_unit(const double* x, const std::vector<double>& b, int joints) {
    std::vector<double> pre(static_cast<std::size_t>(joints), 0.0);
    const double v = b.empty() ? 0.0 : value(b);
    if (!b.empty()) action_pre(b, joints, pre.data());
    net.add_unit(x);
    w.push_back(v);
    actor.insert(actor.end(), pre.begin(), pre.end());
    trace.push_back(0.0);
  }
};

// A module's features at one input, kept while its net is unchanged: act() and update() of
// one step, and update()'s next state and the next act(), see the same inputs, so each
// exp() sum is computed once (the same values, bit for bit, as computing them again).
struct CachedFeatures {
  int module = -1, units = -1;
  std::vector<double> x, b;
  double a_max = 0.0;
};

}  // namespace rlx::hierarchical_detail
