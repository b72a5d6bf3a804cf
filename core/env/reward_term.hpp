#pragma once
// The interface the env loop calls; the terms themselves live in rewards/.
// A term is built once against the env's VarTable (current values, and `prev_<name>` for
// the previous step's states and defined variables) and then evaluated every step.
namespace rlx {

class RewardTerm {
 public:
  virtual ~RewardTerm() = default;
  // Reward of the transition whose values are currently in the bound VarTable.
  virtual double evaluate() const = 0;
};

}  // namespace rlx
