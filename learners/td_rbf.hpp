#pragma once
// td_rbf: Doya's continuous actor-critic on a normalised Gaussian RBF grid (seed 000 slides
// 6-7 and 12; K. Doya, "Reinforcement learning in continuous time and space", Neural
// Computation 12, 2000, section 4; Morimoto & Doya 2001). td_rbf_spec() is declared in
// learners/specs.hpp; docs/learners-classic.md derives the discretisation.
#include <memory>
#include <string>

#include "core/learn/learner.hpp"
#include "learners/rbf_features.hpp"

namespace rlx {

enum class TdRbfSquash { kTanh, kAtan };

// The options of `learner: {type: td_rbf}`; td_rbf_schema() lists them.
struct TdRbfConfig {
  RbfOptions grid;
  double tau = 1.0;                 // discount time constant [s]: gamma = 1 - dt / tau
  double lambda = 0.8;              // eligibility trace decay per step (0 = TD(0))
  double critic_lr = 0.1;           // alpha_c
  double actor_lr = 0.5;            // alpha_a
  bool actor_trace = false;         // eligibility trace on the actor update too
  double noise_sigma = 0.5;         // sigma_0, std of the exploration in pre-squash units
  double noise_tau = 0.0;           // low-pass filter time constant [s] of the noise (0 = white)
  bool noise_value_scaled = false;  // Doya eq. (40): sigma = sigma_0 clip((V1 - V) / (V1 - V0))
  double noise_v0 = 0.0, noise_v1 = 1.0;
  TdRbfSquash squash = TdRbfSquash::kTanh;  // f = tanh, or Doya's f(x) = (2 / pi) atan(pi x / 2)
  RbfConfig rbf;  // the grid for the env's observation, resolved by the factory
};
const Schema<TdRbfConfig>& td_rbf_schema();

std::unique_ptr<Learner> make_td_rbf_learner(const TdRbfConfig& cfg, const LearnerContext& ctx);

}  // namespace rlx
