#pragma once
// lspi: least-squares policy iteration (Lagoudakis & Parr, "Least-Squares Policy Iteration",
// JMLR 4, 2003; seed 000 slide 20) with Q(s, a) = w . phi(s, a), phi(s, a) = the RBF
// features of s (plus a bias) placed in the block of the discrete action a. lspi_spec() is
// declared in learners/specs.hpp; docs/learners-classic.md has the equations.
#include <memory>

#include "core/learn/learner.hpp"
#include "learners/rbf_features.hpp"

namespace rlx {

// The options of `learner: {type: lspi}`; lspi_schema() lists them.
struct LspiConfig {
  RbfOptions grid;
  double gamma = 0.95;
  long samples_per_iteration = 5000;  // new samples between two policy-iteration runs
  long buffer_size = 100000;          // samples kept (oldest dropped)
  long max_iterations = 20;           // LSTD-Q solves per run
  double tolerance = 1e-4;            // stop when ||w - w_old||_2 < tolerance
  double ridge = 0.01;                // (A + ridge I) w = b
  double epsilon = 1.0;               // exploration while collecting (1 = uniform random)
  bool bias = true;                   // a constant feature per action block
  RbfConfig rbf;                      // the grid for the env's observation, resolved by the factory
};
const Schema<LspiConfig>& lspi_schema();

std::unique_ptr<Learner> make_lspi_learner(const LspiConfig& cfg, const LearnerContext& ctx);

}  // namespace rlx
