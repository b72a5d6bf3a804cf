#pragma once
// A plant written in the scenario (`plant: {type: ode, ...}`): states, inputs and parameters
// declared with units, ranges and docs, the derivative of each state as a formula over the
// states, inputs, parameters and t, and optional named outputs (formulas over the states and
// parameters). The formulas are parsed once by muParser (core/expr), the parameters folded
// into them as constants, so a plant instance is fixed by its spec and parameter values.
//
// rhs() is const, allocation-free and thread-safe: the instance's own evaluator serves the
// caller that finds it free (every env builds its own plant, so that is every call rlx
// makes); a concurrent caller on the same instance gets a private evaluator of the same
// formulas, so the numbers do not depend on which thread asks.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/expr/expression.hpp"
#include "core/sim/plant.hpp"

namespace rlx {

// A state or input as written: its range as text (a number, inf, or a formula over the
// parameters such as -u_max), and `default`, the value at which the formulas are checked
// when the plant is built (states: also the documented rest state).
struct OdeQuantitySpec {
  std::string name, unit, doc;
  std::string lo = "-inf", hi = "inf";
  double initial = 0.0;
  bool operator==(const OdeQuantitySpec&) const = default;
};

struct OdeParamSpec {
  std::string name, unit, doc;
  double value = 0.0;
  double lo = -kInf, hi = kInf;  // admissible range (checked for --set values too)
  bool operator==(const OdeParamSpec&) const = default;
};

// A derivative (name: the state) or an output.
struct OdeFormulaSpec {
  std::string name, formula, unit, doc;
  bool operator==(const OdeFormulaSpec&) const = default;
};

struct OdePlantSpec {
  std::string summary;
  std::vector<OdeQuantitySpec> states, inputs;
  std::vector<OdeParamSpec> params;
  std::vector<OdeFormulaSpec> derivatives;  // as written (any order); one per state
  std::vector<OdeFormulaSpec> outputs;
  bool operator==(const OdePlantSpec&) const = default;
};

class OdePlant final : public Plant {
 public:
  static constexpr const char* kType = "ode";

  // Checks the spec and builds the plant, `values` overriding parameter values (name ->
  // text, as --set writes them). Throws ConfigError keyed by the dotted path at fault
  // ("plant.derivatives.omega", "plant.states[2].name", "plant.params.m", ...): a name
  // declared twice, a derivative missing or for an unknown state, an unknown symbol in a
  // formula (with the nearest name), a formula that is not finite at the default state.
  OdePlant(const OdePlantSpec& spec, const OptionValues& values = {});
  ~OdePlant() override;

  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  void outputs(PlantWorkspace* ws, const double* x, double* y) const override;
  OptionValues param_values() const override;

  const OdePlantSpec& spec() const { return spec_; }

  struct Evaluator;

 private:
  std::unique_ptr<Evaluator> make_evaluator() const;
  template <class F>
  void with_evaluator(F&& f) const;

  OdePlantSpec spec_;
  PlantInfo info_;
  Constants constants_;                 // parameter values, in spec order
  std::vector<std::string> derivs_;     // the formula of each state, in state order
  std::vector<double> u_lo_, u_hi_;     // input bounds (ranges evaluated)
  std::unique_ptr<Evaluator> primary_;  // the instance's own evaluator
  mutable std::atomic<bool> busy_{false};
};

}  // namespace rlx
