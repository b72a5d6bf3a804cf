#include "plants/ode_plant.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/config/names.hpp"
#include "core/config_error.hpp"
#include "core/expr/var_table.hpp"

namespace rlx {

// One set of parsed formulas with the variable slots they read. muParser evaluates through
// mutable stacks, so an evaluator serves one caller at a time (see with_evaluator).
struct OdePlant::Evaluator {
  VarTable vars;
  double* t = nullptr;
  std::vector<double*> x, u;
  ExpressionList derivs, outs;
};

namespace {

// Names a formula cannot use for a quantity of its own: the time, muParser's constants and
// functions and rlx's additions (core/expr/expression.hpp).
const std::vector<std::string> kReserved = {
    "t",    "pi",   "_pi",   "_e",    "sin",   "cos",  "tan",   "asin", "acos", "atan", "sinh",
    "cosh", "tanh", "asinh", "acosh", "atanh", "log2", "log10", "log",  "ln",   "exp",  "sqrt",
    "sign", "rint", "abs",   "min",   "max",   "sum",  "avg",   "wrap", "clip", "sq"};

bool is_name(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// A range bound: a number, inf / .inf with an optional sign, or a formula over the
// parameters.
double bound_value(const std::string& text, const Constants& params, const std::string& key) {
  const std::string t = trim(text);
  if (t == "inf" || t == ".inf" || t == "+inf" || t == "+.inf") return kInf;
  if (t == "-inf" || t == "-.inf") return -kInf;
  double v = 0.0;
  try {
    VarTable vars;
    vars.add("inf", kInf);
    v = Expression(t, vars, params).eval();
  } catch (const ExpressionError& e) {
    throw ConfigError(key, std::string(e.what()) +
                               "; expected a number, inf, or a formula "
                               "over the parameters");
  }
  if (std::isnan(v)) throw ConfigError(key, "'" + t + "' is not a number (nan)");
  return v;
}

std::string number_text(double v) { return std::isnan(v) ? "nan" : fmt::format("{}", v); }

std::string values_text(const std::vector<OdeQuantitySpec>& qs, const std::vector<double>& v) {
  std::string out;
  for (std::size_t i = 0; i < qs.size(); ++i)
    out += fmt::format("{}{} = {}", i ? ", " : "", qs[i].name, v[i]);
  return out;
}

}  // namespace

OdePlant::OdePlant(const OdePlantSpec& spec, const OptionValues& values) : spec_(spec) {
  if (spec_.states.empty())
    throw ConfigError("plant.states",
                      "an ode plant needs at least one state; expected a list "
                      "such as [{name: x, unit: m}, ...]");
  // Every name once, across states, inputs, parameters and outputs.
  struct Declared {
    std::string name, what, key;
  };
  std::vector<Declared> declared;
  auto declare = [&](const std::string& name, const std::string& what, const std::string& key) {
    if (!is_name(name))
      throw ConfigError(key, "'" + name +
                                 "' is not a name formulas can use; expected a letter "
                                 "or '_' then letters, digits and '_'");
    if (std::find(kReserved.begin(), kReserved.end(), name) != kReserved.end())
      throw ConfigError(key, "'" + name +
                                 "' is reserved (the time t, a constant or a "
                                 "function of the formulas); expected another name");
    for (const auto& d : declared)
      if (d.name == name)
        throw ConfigError(
            key, fmt::format("{} '{}' is declared twice: it is already {} {} ({})", what, name,
                             d.what == "output" ? "an" : "a", d.what, d.key));
    declared.push_back({name, what, key});
  };
  for (std::size_t i = 0; i < spec_.states.size(); ++i)
    declare(spec_.states[i].name, "state", fmt::format("plant.states[{}].name", i));
  for (std::size_t i = 0; i < spec_.inputs.size(); ++i)
    declare(spec_.inputs[i].name, "input", fmt::format("plant.inputs[{}].name", i));
  for (const auto& p : spec_.params) declare(p.name, "parameter", "plant.params." + p.name);
  for (const auto& y : spec_.outputs) declare(y.name, "output", "plant.outputs." + y.name);

  // Parameters: the spec's values, then the overrides, each checked against its range.
  std::vector<std::string> param_names;
  for (const auto& p : spec_.params) param_names.push_back(p.name);
  for (auto& p : spec_.params) {
    if (!(p.lo <= p.hi))
      throw ConfigError("plant.params." + p.name,
                        fmt::format("range [{}, {}] is empty", p.lo, p.hi));
    if (!std::isfinite(p.value) || p.value < p.lo || p.value > p.hi)
      throw ConfigError("plant.params." + p.name,
                        fmt::format("value {} is outside its range [{}, {}]", p.value, p.lo, p.hi));
  }
  for (const auto& entry : values) {
    // Not a structured binding: clang 14 cannot capture one in the lambda below.
    const std::string& name = entry.first;
    const std::string& text = entry.second;
    auto it = std::find_if(spec_.params.begin(), spec_.params.end(),
                           [&](const OdeParamSpec& p) { return p.name == name; });
    if (it == spec_.params.end())
      throw ConfigError("plant.params." + name,
                        unknown_name_message("parameter", name, param_names));
    OptionInfo o;
    o.name = name;
    o.lo = it->lo;
    o.hi = it->hi;
    try {
      it->value = parse_number_text(text, o);
    } catch (const std::invalid_argument& e) {
      throw ConfigError("plant.params." + name, "'" + text + "': " + e.what());
    }
  }
  for (const auto& p : spec_.params) constants_.emplace_back(p.name, p.value);

  // One derivative per state, put in state order.
  std::vector<std::string> state_names;
  for (const auto& s : spec_.states) state_names.push_back(s.name);
  derivs_.assign(spec_.states.size(), "");
  for (const auto& d : spec_.derivatives) {
    const auto it = std::find(state_names.begin(), state_names.end(), d.name);
    if (it == state_names.end())
      throw ConfigError("plant.derivatives." + d.name, "derivative of unknown state '" + d.name +
                                                           "'" + did_you_mean(d.name, state_names) +
                                                           "; states: " + join_names(state_names));
    derivs_[static_cast<std::size_t>(it - state_names.begin())] = d.formula;
  }
  for (std::size_t i = 0; i < derivs_.size(); ++i)
    if (trim(derivs_[i]).empty())
      throw ConfigError("plant.derivatives", "no derivative for state '" + state_names[i] +
                                                 "'; expected " + state_names[i] +
                                                 ": FORMULA (every state needs one)");

  // Input bounds (formulas over the parameters allowed) and the documented state ranges.
  auto bounds = [&](const OdeQuantitySpec& q, const std::string& key, Quantity& out) {
    out = {q.name, q.unit, q.doc, bound_value(q.lo, constants_, key),
           bound_value(q.hi, constants_, key)};
    if (!(out.lo <= out.hi))
      throw ConfigError(key,
                        fmt::format("range [{}, {}] of '{}' is empty", out.lo, out.hi, q.name));
  };
  info_.name = kType;
  info_.summary = spec_.summary.empty() ? "ODE plant written in the scenario" : spec_.summary;
  info_.equation = "the scenario's plant.derivatives";
  for (std::size_t i = 0; i < spec_.states.size(); ++i) {
    Quantity q;
    bounds(spec_.states[i], fmt::format("plant.states[{}].range", i), q);
    info_.states.push_back(q);
  }
  for (std::size_t i = 0; i < spec_.inputs.size(); ++i) {
    Quantity q;
    bounds(spec_.inputs[i], fmt::format("plant.inputs[{}].range", i), q);
    info_.inputs.push_back(q);
    u_lo_.push_back(q.lo);
    u_hi_.push_back(q.hi);
  }
  for (const auto& y : spec_.outputs) info_.outputs.push_back({y.name, y.unit, y.doc, -kInf, kInf});
  for (const auto& p : spec_.params) {
    OptionInfo o;
    o.name = p.name;
    o.kind = OptionKind::number;
    o.default_value = format_number(p.value);
    o.doc = p.doc;
    o.lo = p.lo;
    o.hi = p.hi;
    o.unit = p.unit;
    info_.params.push_back(o);
  }
  std::string eqs;
  for (std::size_t i = 0; i < derivs_.size(); ++i)
    eqs += fmt::format("{}{}' = {}", i ? "; " : "", state_names[i], derivs_[i]);
  for (const auto& y : spec_.outputs) eqs += fmt::format("; {} = {}", y.name, y.formula);
  info_.assumptions = eqs + ". Inputs are clipped to their ranges before the formulas see them.";
  info_.default_integrator = "dp45";
  info_.default_substeps = 1;
  info_.default_dt = 0.02;

  // Each formula on its own first, so an error names the key at fault.
  {
    Evaluator probe;
    probe.vars.add("t");
    for (const auto& s : spec_.states) probe.vars.add(s.name);
    for (const auto& in : spec_.inputs) probe.vars.add(in.name);
    for (std::size_t i = 0; i < derivs_.size(); ++i) {
      try {
        Expression(derivs_[i], probe.vars, constants_);
      } catch (const ExpressionError& e) {
        throw ConfigError("plant.derivatives." + state_names[i], e.what());
      }
    }
    std::vector<std::string> not_state = {"t"};
    for (const auto& in : spec_.inputs) not_state.push_back(in.name);
    for (const auto& y : spec_.outputs) {
      for (const auto& id : identifiers_in(y.formula))
        if (std::find(not_state.begin(), not_state.end(), id) != not_state.end())
          throw ConfigError("plant.outputs." + y.name,
                            "in formula '" + y.formula + "': '" + id +
                                "' is not a state or a parameter; an output is a function of "
                                "the state (and the parameters) alone");
      try {
        Expression(y.formula, probe.vars, constants_);
      } catch (const ExpressionError& e) {
        throw ConfigError("plant.outputs." + y.name, e.what());
      }
    }
  }
  primary_ = make_evaluator();

  // Every formula finite at the default state and input.
  std::vector<double> x0, u0, f(derivs_.size()), y(spec_.outputs.size());
  for (const auto& s : spec_.states) x0.push_back(s.initial);
  for (std::size_t j = 0; j < spec_.inputs.size(); ++j)
    u0.push_back(clip(spec_.inputs[j].initial, u_lo_[j], u_hi_[j]));
  rhs(0.0, x0.data(), u0.data(), f.data());
  const std::string at = "at the default state (" + values_text(spec_.states, x0) +
                         (spec_.inputs.empty() ? "" : "; " + values_text(spec_.inputs, u0)) +
                         ", t = 0)";
  const std::string fix =
      "; expected a formula defined there (or give the states a default: "
      "where it is)";
  for (std::size_t i = 0; i < f.size(); ++i)
    if (!std::isfinite(f[i]))
      throw ConfigError(
          "plant.derivatives." + state_names[i],
          fmt::format("'{}' evaluates to {} {}{}", derivs_[i], number_text(f[i]), at, fix));
  outputs(nullptr, x0.data(), y.data());
  for (std::size_t i = 0; i < y.size(); ++i)
    if (!std::isfinite(y[i]))
      throw ConfigError("plant.outputs." + spec_.outputs[i].name,
                        fmt::format("'{}' evaluates to {} {}{}", spec_.outputs[i].formula,
                                    number_text(y[i]), at, fix));
}

OdePlant::~OdePlant() = default;

std::unique_ptr<OdePlant::Evaluator> OdePlant::make_evaluator() const {
  auto ev = std::make_unique<Evaluator>();
  ev->t = ev->vars.address(ev->vars.add("t"));
  for (const auto& s : spec_.states) ev->x.push_back(ev->vars.address(ev->vars.add(s.name)));
  for (const auto& in : spec_.inputs) ev->u.push_back(ev->vars.address(ev->vars.add(in.name)));
  ev->derivs = ExpressionList(derivs_, ev->vars, constants_);
  std::vector<std::string> outs;
  for (const auto& y : spec_.outputs) outs.push_back(y.formula);
  ev->outs = ExpressionList(outs, ev->vars, constants_);
  return ev;
}

template <class F>
void OdePlant::with_evaluator(F&& f) const {
  if (!busy_.exchange(true, std::memory_order_acquire)) {
    struct Release {
      std::atomic<bool>& busy;
      ~Release() { busy.store(false, std::memory_order_release); }
    } release{busy_};
    f(*primary_);
    return;
  }
  // Another thread is evaluating on this instance: the same formulas, parsed afresh (this
  // allocates; rlx itself never shares a plant between threads).
  const auto own = make_evaluator();
  f(*own);
}

void OdePlant::rhs(double t, const double* x, const double* u, double* dxdt) const {
  with_evaluator([&](Evaluator& ev) {
    *ev.t = t;
    for (std::size_t i = 0; i < ev.x.size(); ++i) *ev.x[i] = x[i];
    for (std::size_t j = 0; j < ev.u.size(); ++j) *ev.u[j] = clip(u[j], u_lo_[j], u_hi_[j]);
    ev.derivs.eval(dxdt);
  });
}

void OdePlant::outputs(PlantWorkspace*, const double* x, double* y) const {
  if (spec_.outputs.empty()) return;
  with_evaluator([&](Evaluator& ev) {
    for (std::size_t i = 0; i < ev.x.size(); ++i) *ev.x[i] = x[i];
    ev.outs.eval(y);
  });
}

OptionValues OdePlant::param_values() const {
  OptionValues out;
  for (const auto& p : spec_.params) out.emplace_back(p.name, format_number(p.value));
  return out;
}

}  // namespace rlx
