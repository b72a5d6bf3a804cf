// The scenario loader: every error class with the message a user sees (file:line:col, key,
// what was expected, the nearest valid name), --set overrides, and the write-back round trip
// load(to_yaml(load(f))) == load(f), field by field and bit for bit.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

#include "scenarios/grid.hpp"
#include "scenarios/scenario.hpp"

using namespace rlx;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

// Line numbers in the tests below count from the line that starts the literal.
const char* const kFull = R"yaml(name: cp-swingup
description: the design example, with every section
plant:
  type: cartpole
  params: {m: 0.3553, a: 0.42, J: 0.03614}
  integrator: {method: dp45, rtol: 1.0e-6, max_step: 0.005}
  dt: 0.02
env:
  max_steps: 500
  init: {x: "uniform(-0.5, 0.5)", theta: "uniform(-pi, pi)", omega: 0.25}
  goals: {xd: "uniform(-0.65, 0.65)", od: "choice(-1, 1)"}
  define:
    e_x: x - xd
    e_x2: e_x * e_x
  observe: [x, v, cos(theta), sin(theta), omega, xd, od]
  terminate_if: abs(x) > 0.65
  success_if: abs(x - xd) < 0.05
  normalize_actions: false
  sensors:
    - {type: encoder, variable: theta, resolution: 2*pi/4096, velocity: omega}
    - {type: gaussian, variable: x, sigma: 0.001}
reward:
  product:
    - {term: linear_decay, error: x - xd, scale: 1.3, power: 2}
    - {term: linear_decay, error: "wrap(theta)", scale: pi, power: 2}
control:
  lqr: {q: [1, 1, 10, 1], r: [0.1], goal: {theta: 0}}
  pd:
    - {error: theta, rate: omega, kp: 20, kd: 2}
)yaml";

const char* const kMinimal = R"(name: pend
plant: {type: pendulum}
)";

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load_scenario_text(text, "t.yaml", overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

// A cartpole scenario with `extra` appended (indented by the caller).
std::string cartpole(const std::string& extra) {
  return "name: t\nplant:\n  type: cartpole\n" + extra;
}

// Field-by-field equality of everything the loader produces (not the locations, which
// differ between a file and its write-back by design). Doubles compare exactly.
// Everything a scenario holds but where it was written (source file, key locations).
void check_same(const Scenario& a, const Scenario& b) {
  CHECK(a.name == b.name);
  CHECK(a.description == b.description);
  CHECK(a.plant == b.plant);
  CHECK(a.env == b.env);
  CHECK(a.reward == b.reward);
  CHECK(a.control == b.control);
  CHECK(a.learner == b.learner);
  CHECK(a.train == b.train);
}

void check_round_trip(const Scenario& s) {
  const std::string yaml = scenario_to_yaml(s);
  INFO(yaml);
  const Scenario back = load_scenario_text(yaml, "resolved.yaml");
  check_same(s, back);
  // Writing is a fixed point: the resolved text itself re-writes unchanged.
  CHECK(scenario_to_yaml(back) == yaml);
}

std::string param(const Scenario& s, const std::string& name) {
  for (const auto& [n, v] : s.plant.params)
    if (n == name) return v;
  FAIL("no parameter " << name);
  return "";
}

}  // namespace

TEST_CASE("a full scenario loads into the typed structs", "[unit][loader]") {
  const Scenario s = load_scenario_text(kFull, "cp.yaml");
  CHECK(s.name == "cp-swingup");
  CHECK(s.plant.type == "cartpole");
  // Every plant parameter is listed, written ones replaced, in the plant's order.
  REQUIRE(s.plant.params.size() == 6);
  CHECK(s.plant.params[0] == std::pair<std::string, std::string>("m", "0.3553"));
  CHECK(param(s, "d") == "0.005");  // the default of 001 Table 3.1
  CHECK(s.plant.integrator.method == "dp45");
  CHECK(s.plant.integrator.rtol == 1e-6);
  CHECK(s.plant.integrator.atol == 1e-9);   // IntegratorConfig's default
  CHECK(s.plant.integrator.substeps == 1);  // the plant's default, resolved
  CHECK(s.plant.integrator.max_step == 0.005);
  CHECK(s.plant.dt == 0.02);

  CHECK(s.env.max_steps == 500);
  REQUIRE(s.env.init.size() == 3);
  CHECK(s.env.init[1].first == "theta");
  CHECK(s.env.init[1].second.kind == Distribution::Kind::uniform);
  CHECK(s.env.init[1].second.args == std::vector<double>{-M_PI, M_PI});
  CHECK(s.env.init[2].second.kind == Distribution::Kind::constant);
  REQUIRE(s.env.goals.size() == 2);
  CHECK(s.env.goals[1].second.args == std::vector<double>{-1, 1});
  REQUIRE(s.env.define.size() == 2);
  CHECK(s.env.define[1] == std::pair<std::string, std::string>("e_x2", "e_x * e_x"));
  CHECK(s.env.observe ==
        std::vector<std::string>{"x", "v", "cos(theta)", "sin(theta)", "omega", "xd", "od"});
  CHECK(s.env.terminate_if == std::vector<std::string>{"abs(x) > 0.65"});
  CHECK(s.env.success_if == "abs(x - xd) < 0.05");
  CHECK_FALSE(s.env.normalize_actions);
  REQUIRE(s.env.sensors.size() == 2);
  CHECK(s.env.sensors[0].type == "encoder");
  CHECK(s.env.sensors[0].resolution == Approx(2 * M_PI / 4096).epsilon(1e-15));
  CHECK(s.env.sensors[0].velocity == "omega");
  CHECK(s.env.sensors[1].sigma == 0.001);

  // The product shorthand is stored as the canonical node; values keep the written text
  // (scale: pi stays "pi") and the term's defaults follow the written values.
  CHECK(s.reward.term == "product");
  REQUIRE(s.reward.terms.size() == 2);
  const RewardConfig& rt = s.reward.terms[1];
  CHECK(rt.term == "linear_decay");
  REQUIRE(rt.values.size() == 4);
  CHECK(rt.values[0] == std::pair<std::string, std::string>("error", "wrap(theta)"));
  CHECK(rt.values[1] == std::pair<std::string, std::string>("scale", "pi"));
  CHECK(rt.values[3] == std::pair<std::string, std::string>("clip_at_zero", "1"));
  REQUIRE(s.reward.values.size() == 1);  // product's own `scale`, defaulted
  CHECK(s.reward.values[0].first == "scale");

  CHECK(s.control.lqr.q == std::vector<double>{1, 1, 10, 1});
  CHECK(s.control.lqr.r == std::vector<double>{0.1});
  REQUIRE(s.control.pd.size() == 1);
  CHECK(s.control.pd[0].input == "u");  // "" resolved to the plant's first input
  CHECK(s.control.pd[0].kp == 20);
}

TEST_CASE("where() names the line and column of every visited key", "[unit][loader]") {
  const Scenario s = load_scenario_text(kFull, "cp.yaml");
  CHECK(s.where("plant") == "cp.yaml:3:1");
  CHECK(s.where("plant.params.m") == "cp.yaml:5:12");
  CHECK(s.where("plant.integrator.rtol") == "cp.yaml:6:30");
  CHECK(s.where("env.init.theta") == "cp.yaml:10:35");
  CHECK(s.where("env.define.e_x2") == "cp.yaml:14:5");
  CHECK(s.where("env.observe[2]") == "cp.yaml:15:19");
  CHECK(s.where("env.sensors[1].sigma") == "cp.yaml:21:37");
  // The shorthand's children are located under their canonical path reward.terms[i].
  CHECK(s.where("reward.terms[0]") == "cp.yaml:24:7");
  CHECK(s.where("reward.terms[1].scale") == "cp.yaml:25:50");
  CHECK(s.where("control.pd[0].kd") == "cp.yaml:29:43");
  // Unvisited keys fall back to the nearest recorded parent, then to the file.
  CHECK(s.where("reward.terms[1].scale.inner") == "cp.yaml:25:50");
  CHECK(s.where("env.observe[9]") == "cp.yaml:15:3");
  CHECK(s.where("learner.hidden") == "cp.yaml");
}

TEST_CASE("defaults are resolved from the plant", "[unit][loader]") {
  const Scenario s = load_scenario_text(kMinimal, "pend.yaml");
  CHECK(s.plant.integrator.method == "rk4");
  CHECK(s.plant.integrator.substeps == 1);
  CHECK(s.plant.dt == 0.02);
  REQUIRE(s.plant.params.size() == 5);
  CHECK(param(s, "g") == "9.81");
  CHECK(s.env.max_steps == 1000);
  CHECK(s.env.init.empty());
  CHECK(s.env.normalize_actions);
  CHECK(s.reward.term.empty());
  // Flags read as true/false or 0/1.
  const Scenario m = load_scenario_text(
      "name: m\nplant:\n  type: meur_longitudinal\n  params: {linear: true}\n", "m.yaml");
  CHECK(param(m, "linear") == "true");
  CHECK(param(load_scenario_text(
                  "name: m\nplant:\n  type: meur_longitudinal\n  params: {linear: 1}\n", "m.yaml"),
              "linear") == "true");
  check_round_trip(m);
}

TEST_CASE("YAML syntax errors carry the parser's position", "[unit][loader]") {
  // yaml-cpp reports where it noticed the problem: the line after the unclosed bracket.
  CHECK_THAT(error_of("name: t\nplant: {type: cartpole\nenv: {}\n"),
             StartsWith("t.yaml:3:4: invalid YAML: end of map flow not found"));
  CHECK_THAT(error_of("name: t\nplant:\n  type: [cartpole\n"),
             StartsWith("t.yaml:4:1: invalid YAML: end of sequence flow not found"));
  CHECK_THAT(error_of("name: t\nplant:\n\ttype: cartpole\n"),
             StartsWith("t.yaml:3:6: invalid YAML: illegal map value"));
}

TEST_CASE("unknown keys are rejected with the nearest valid key", "[unit][loader]") {
  CHECK(error_of(cartpole("  dtt: 0.01\n")) ==
        "t.yaml:4:3: plant.dtt: unknown key 'dtt' (did you mean 'dt'?); expected one of type, "
        "params, integrator, dt");
  CHECK_THAT(error_of(cartpole("env:\n  max_step: 10\n")),
             StartsWith("t.yaml:5:3: env.max_step: unknown key 'max_step' (did you mean "
                        "'max_steps'?)"));
  CHECK_THAT(error_of(cartpole("  integrator: {method: rk4, substep: 4}\n")),
             StartsWith("t.yaml:4:29: plant.integrator.substep: unknown key 'substep' (did you "
                        "mean 'substeps'?)"));
  CHECK_THAT(error_of("nme: t\nplant: {type: cartpole}\n"),
             StartsWith("t.yaml:1:1: nme: unknown key 'nme' (did you mean 'name'?)"));
  // A reward parameter that the term does not take.
  CHECK_THAT(error_of(cartpole("reward: {term: linear_decay, error: x, scal: 2}\n")),
             StartsWith("t.yaml:4:40: reward.scal: unknown linear_decay parameter 'scal' (did "
                        "you mean 'scale'?); expected one of term, error, scale, power"));
  CHECK_THAT(error_of(cartpole("reward: {term: linear_decay, error: x, terms: []}\n")),
             Contains("is not a combinator"));
  CHECK_THAT(error_of(cartpole("env:\n  sensors:\n    - {type: gaussian, variable: x, "
                               "resolution: 0.1}\n")),
             StartsWith("t.yaml:6:37: env.sensors[0].resolution: unknown key 'resolution'"));
  CHECK_THAT(error_of(cartpole("learner: {type: sax}\n")),
             StartsWith("t.yaml:4:17: learner.type: unknown learner 'sax' (did you mean 'sac'?)"));
  CHECK_THAT(error_of(cartpole("learner: {type: sac, learning_rat: 1}\n")),
             Contains("learner.learning_rat: unknown sac hyperparameter 'learning_rat' (did you "
                      "mean 'learning_rate'?)"));
  CHECK_THAT(error_of(cartpole("learner: {type: sac, batch_size: many}\n")),
             StartsWith("t.yaml:4:34: learner.batch_size:"));
  CHECK_THAT(error_of(cartpole("train: {stepz: 10}\n")),
             Contains("train.stepz: unknown key 'stepz' (did you mean 'steps'?)"));
  CHECK_THAT(error_of(cartpole("  dt: 0.1\n  dt: 0.2\n")),
             StartsWith("t.yaml:5:3: plant.dt: duplicate key 'dt'"));
}

TEST_CASE("values of the wrong type are rejected", "[unit][loader]") {
  CHECK(error_of(cartpole("  dt: fast\n")) ==
        "t.yaml:4:7: plant.dt: 'fast' is not a number; expected a number (or a constant such "
        "as pi/2)");
  CHECK(error_of(cartpole("env:\n  observe: {x: 1}\n")) ==
        "t.yaml:5:12: env.observe: is a mapping; expected a list [a, b, ...]");
  CHECK_THAT(error_of(cartpole("env:\n  max_steps: 2.5\n")),
             StartsWith("t.yaml:5:14: env.max_steps: 2.5 is not a whole number"));
  CHECK_THAT(error_of(cartpole("env:\n  normalize_actions: maybe\n")),
             StartsWith("t.yaml:5:22: env.normalize_actions: is 'maybe'; expected true or false"));
  CHECK_THAT(error_of(cartpole("  params: [1, 2]\n")),
             StartsWith("t.yaml:4:11: plant.params: is a list; expected a mapping"));
  CHECK_THAT(error_of(cartpole("reward: {term: linear_decay, error: x, scale: x - 1}\n")),
             StartsWith("t.yaml:4:47: reward.scale: 'x - 1' is not a number"));
  CHECK_THAT(error_of(cartpole("control:\n  lqr: {q: [1, 1, 1]}\n")),
             StartsWith("t.yaml:5:12: control.lqr.q: 3 values for 4 states"));
  // Constants are numbers too.
  CHECK(load_scenario_text(cartpole("  dt: 1/50\n"), "t.yaml").plant.dt == Approx(0.02));
}

TEST_CASE("values out of range are rejected", "[unit][loader]") {
  CHECK(error_of(cartpole("  dt: 0\n")) ==
        "t.yaml:4:7: plant.dt: 0 is out of range; expected a number > 0");
  CHECK(error_of(cartpole("  integrator: {rtol: -1e-6}\n")) ==
        "t.yaml:4:22: plant.integrator.rtol: -1e-06 is out of range; expected a number > 0");
  CHECK(error_of(cartpole("  integrator: {method: rk4, substeps: 0}\n")) ==
        "t.yaml:4:39: plant.integrator.substeps: 0 is out of range; expected a whole number "
        ">= 1");
  CHECK(error_of(cartpole("  params: {m: -1}\n")) ==
        "t.yaml:4:15: plant.params.m: '-1': out of range; expected a value in [1e-06, 1000] kg");
  CHECK_THAT(
      error_of("name: t\nplant: {type: meur_longitudinal, params: {linear: 2}}\n"),
      Contains("t.yaml:2:51: plant.params.linear: '2': not a boolean; expected true or false"));
  CHECK_THAT(error_of(cartpole("env:\n  sensors:\n    - {type: gaussian, variable: x, "
                               "sigma: -1}\n")),
             StartsWith("t.yaml:6:44: env.sensors[0].sigma: -1 is out of range"));
  CHECK_THAT(error_of(cartpole("env:\n  max_steps: 0\n")),
             Contains("expected a whole number >= 1"));
  CHECK_THAT(
      error_of(cartpole("reward:\n  sum:\n    - {term: expr, formula: x}\n  weights: [1, 2]\n")),
      StartsWith("t.yaml:7:12: reward.weights: 2 weights for 1 terms"));
}

TEST_CASE("missing required keys are named", "[unit][loader]") {
  CHECK(error_of("plant: {type: cartpole}\n") ==
        "t.yaml:1:1: missing required key 'name'; expected name: a short scenario name");
  CHECK_THAT(error_of("name: t\nplant:\n  dt: 0.1\n"),
             StartsWith("t.yaml:3:3: plant: missing required key 'type'; expected type: one of "));
  CHECK_THAT(error_of("name: t\n"), Contains("missing required key 'plant'"));
  CHECK_THAT(error_of(cartpole("reward:\n  term: linear_decay\n  scale: 2\n")),
             StartsWith("t.yaml:5:3: reward: missing required parameter 'error' of reward "
                        "'linear_decay'"));
  CHECK_THAT(error_of(cartpole("reward: {scale: 2}\n")),
             Contains("reward: missing required key 'term'"));
  CHECK_THAT(error_of(cartpole("env:\n  sensors: [{type: encoder, variable: x}]\n")),
             Contains("missing required key 'resolution' of a encoder sensor"));
  CHECK_THAT(error_of("", {}), Contains("the scenario is empty"));
}

TEST_CASE("unknown plant, integrator, reward and state names suggest the nearest",
          "[unit][loader]") {
  CHECK_THAT(error_of("name: t\nplant: {type: cartpol}\n"),
             StartsWith("t.yaml:2:15: plant.type: unknown plant 'cartpol' (did you mean "
                        "'cartpole'?); expected one of "));
  CHECK_THAT(error_of(cartpole("  integrator: {method: rk5}\n")),
             StartsWith("t.yaml:4:24: plant.integrator.method: unknown integrator 'rk5' (did "
                        "you mean 'rk4'?)"));
  CHECK_THAT(error_of(cartpole("reward:\n  sum:\n    - {term: linear_decy, error: x}\n")),
             StartsWith("t.yaml:6:14: reward.terms[0].term: unknown reward term 'linear_decy' "
                        "(did you mean 'linear_decay'?)"));
  CHECK(error_of(cartpole("env:\n  init: {thetta: 0.1}\n")) ==
        "t.yaml:5:10: env.init.thetta: unknown cartpole state 'thetta' (did you mean "
        "'theta'?); expected one of x, v, theta, omega");
  CHECK_THAT(error_of(cartpole("env:\n  sensors: [{type: gaussian, variable: tehta, sigma: 1}]\n")),
             Contains("env.sensors[0].variable: unknown cartpole state 'tehta' (did you mean "
                      "'theta'?)"));
  CHECK_THAT(error_of(cartpole("env:\n  sensors: [{type: gausian, variable: x}]\n")),
             Contains("unknown sensor type 'gausian' (did you mean 'gaussian'?)"));
  CHECK_THAT(error_of(cartpole("control:\n  pd: [{input: w, error: theta}]\n")),
             Contains("control.pd[0].input: unknown cartpole input 'w'"));
  CHECK_THAT(error_of(cartpole("control:\n  lqr: {goal: {thta: 0}}\n")),
             Contains("control.lqr.goal.thta: unknown cartpole state 'thta' (did you mean "
                      "'theta'?)"));
}

TEST_CASE("goal and define names may not shadow plant names", "[unit][loader]") {
  CHECK(error_of(cartpole("env:\n  goals: {x: 0.5}\n")) ==
        "t.yaml:5:11: env.goals.x: 'x' is already a state of cartpole; expected a goal name "
        "different from every state, input and parameter");
  CHECK_THAT(error_of(cartpole("env:\n  define: {m: x}\n")),
             Contains("env.define.m: 'm' is already a parameter of cartpole"));
  CHECK_THAT(error_of(cartpole("env:\n  define: {u: x}\n")),
             Contains("'u' is already an input of cartpole"));
  CHECK_THAT(error_of(cartpole("env:\n  goals: {xd: 0}\n  define: {xd: x}\n")),
             Contains("env.define.xd: 'xd' is already defined in env.goals"));
  CHECK_THAT(error_of(cartpole("env:\n  define: {prev_e: x}\n")),
             Contains("reserved prefix prev_"));
  CHECK_THAT(error_of(cartpole("env:\n  goals: {2x: 0}\n")),
             Contains("'2x' is not a valid variable name"));
}

TEST_CASE("a missing file is reported", "[unit][loader]") {
  try {
    load_scenario("/nonexistent/x.yaml");
    FAIL("no error");
  } catch (const ScenarioError& e) {
    CHECK_THAT(e.what(), StartsWith("cannot open '/nonexistent/x.yaml': No such file"));
  }
}

TEST_CASE("distribution strings in init and goals", "[unit][loader]") {
  const Scenario s = load_scenario_text(
      cartpole("env:\n  init:\n    x: 0.5\n    v: -pi/4\n    theta: uniform(-pi/2, pi/2)\n"
               "    omega: normal(0, 0.1)\n  goals:\n    od: choice(-1, 1, 2)\n"),
      "t.yaml");
  REQUIRE(s.env.init.size() == 4);
  CHECK(s.env.init[0].second.kind == Distribution::Kind::constant);
  CHECK(s.env.init[0].second.args == std::vector<double>{0.5});
  CHECK(s.env.init[1].second.args[0] == Approx(-M_PI / 4).epsilon(1e-15));
  CHECK(s.env.init[2].second.kind == Distribution::Kind::uniform);
  CHECK(s.env.init[2].second.args[1] == Approx(M_PI / 2).epsilon(1e-15));
  CHECK(s.env.init[3].second.kind == Distribution::Kind::normal);
  CHECK(s.env.init[3].second.args == std::vector<double>{0, 0.1});
  CHECK(s.env.goals[0].second.kind == Distribution::Kind::choice);
  CHECK(s.env.goals[0].second.args == std::vector<double>{-1, 1, 2});
  check_round_trip(s);

  CHECK_THAT(error_of(cartpole("env:\n  init: {x: \"uniform(1, 0)\"}\n")),
             StartsWith("t.yaml:5:13: env.init.x: uniform(a, b) needs two arguments with a <= b"));
  CHECK_THAT(error_of(cartpole("env:\n  init: {x: \"gauss(0, 1)\"}\n")),
             Contains("expected a number, uniform(a, b), normal(mu, sigma) or choice"));
  // Unquoted in a flow mapping, the comma splits the value: say so instead of a parse error.
  CHECK_THAT(error_of(cartpole("env:\n  init: {x: uniform(-0.5, 0.5)}\n")),
             StartsWith("t.yaml:5:13: env.init.x: 'uniform(-0.5' has unbalanced parentheses"));
  CHECK_THAT(error_of(cartpole("env:\n  observe: [x, max(x, v)]\n")),
             StartsWith("t.yaml:5:16: env.observe[1]: 'max(x' has unbalanced parentheses"));
}

TEST_CASE("--set overrides are applied before validation", "[unit][loader]") {
  const Scenario s = load_scenario_text(
      kFull, "cp.yaml",
      {"plant.dt=0.01", "env.init.theta=uniform(-0.1,0.1)", "reward.terms[0].scale=2",
       "env.observe=[x, v]", "plant.integrator.substeps=4", "env.goals.extra=0.5",
       "control.lqr.r=[0.5]"});
  CHECK(s.plant.dt == 0.01);
  CHECK(s.env.init[1].second.args == std::vector<double>{-0.1, 0.1});
  CHECK(s.reward.terms[0].values[1] == std::pair<std::string, std::string>("scale", "2"));
  CHECK(s.env.observe == std::vector<std::string>{"x", "v"});
  CHECK(s.plant.integrator.substeps == 4);
  CHECK(s.env.goals.back().first == "extra");
  CHECK(s.control.lqr.r == std::vector<double>{0.5});
  // Overridden keys are located at the override; the rest keep their lines.
  CHECK(s.where("plant.dt") == "--set plant.dt");
  CHECK(s.where("env.observe[1]") == "--set env.observe");
  CHECK(s.where("reward.terms[0].scale") == "--set reward.terms[0].scale");
  CHECK(s.where("reward.terms[0].error") == "cp.yaml:24:28");
  CHECK(s.where("plant.params.m") == "cp.yaml:5:12");

  // Missing maps are created on the way down.
  const Scenario m = load_scenario_text(kMinimal, "pend.yaml", {"plant.params.mu=0.1"});
  CHECK(param(m, "mu") == "0.1");
  CHECK(m.where("plant.params") == "--set plant.params.mu");
}

TEST_CASE("--set errors name the override", "[unit][loader]") {
  CHECK(error_of(kFull, {"plant.dt=abc"}) ==
        "--set plant.dt: plant.dt: 'abc' is not a number; expected a number (or a constant "
        "such as pi/2)");
  CHECK(error_of(kFull, {"plant.dtt=0.1"}) ==
        "--set plant.dtt: plant.dtt: unknown key 'dtt' (did you mean 'dt'?); expected one of "
        "type, params, integrator, dt");
  CHECK(error_of(kFull, {"reward.terms[5].scale=1"}) ==
        "--set reward.terms[5].scale: index [5] is out of range: 'reward.terms' has 2 "
        "elements; expected an index below 2");
  CHECK_THAT(error_of(kFull, {"plant.dt.x=1"}),
             StartsWith("--set plant.dt.x: cannot descend into 'plant.dt', which holds the "
                        "value '0.02'"));
  CHECK_THAT(error_of(kFull, {"env.observe.x=1"}),
             StartsWith("--set env.observe.x: 'env.observe' is a list; index it as "
                        "env.observe[i]"));
  CHECK_THAT(error_of(kFull, {"plant.dt"}), StartsWith("--set plant.dt: no '=' in the override"));
  CHECK_THAT(error_of(kFull, {"plant..dt=1"}), Contains("empty key name"));
  CHECK_THAT(error_of(kFull, {"env.observe=[x, "}), Contains("is not valid YAML"));
  CHECK_THAT(error_of(kFull, {"learner.hidden=[64, 64]"}),
             StartsWith("--set learner.hidden: learner: missing required key 'type'"));
}

TEST_CASE("the resolved YAML re-loads to equal structs", "[unit][loader]") {
  SECTION("full scenario") { check_round_trip(load_scenario_text(kFull, "cp.yaml")); }
  SECTION("minimal scenario, every default written out") {
    const Scenario s = load_scenario_text(kMinimal, "pend.yaml");
    const std::string yaml = scenario_to_yaml(s);
    CHECK_THAT(yaml, Contains("method: rk4"));
    CHECK_THAT(yaml, Contains("dt: 0.02"));
    CHECK_THAT(yaml, Contains("mu: 0.01"));
    CHECK_THAT(yaml, Contains("max_steps: 1000"));
    check_round_trip(s);
  }
  SECTION("doubles survive bit for bit") {
    const Scenario s = load_scenario_text(
        kMinimal, "pend.yaml",
        {"plant.params.m=0.30000000000000004", "plant.dt=0.1234567890123456789",
         "plant.integrator.rtol=3.3333333333333335e-07", "plant.params.mu=1e-300",
         "env.define.odd=\"a: b # c\"", "env.observe=[\"-theta\", \"[x]\", '\"q\"', ~x]"});
    CHECK(param(s, "m") == "0.30000000000000004");
    CHECK(std::stod(param(s, "m")) == 0.30000000000000004);
    CHECK(s.plant.dt == 0.1234567890123456789);
    check_round_trip(s);
  }
  SECTION("tricky text stays text") {
    const Scenario s = load_scenario_text(
        cartpole("env:\n  define: {yes_: x, n: \"true\", hash: \"x #1\"}\n"
                 "  terminate_if: [\"x > 1\", \"v < -1\"]\n"
                 "reward:\n  term: exponential\n  error: \"'x'\"\n  argument: quadratic\n"),
        "t.yaml");
    check_round_trip(s);
  }
}

TEST_CASE("every shipped scenario loads and round-trips", "[unit][loader]") {
  const std::filesystem::path dir = std::string(RLX_SOURCE_DIR) + "/scenarios";
  REQUIRE(std::filesystem::is_directory(dir));
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path().string());
    if (is_grid_file(entry.path().string())) {  // grids: tests/test_sweep.cpp
      CHECK_NOTHROW(load_grid(entry.path().string()));
      continue;
    }
    Scenario s;
    REQUIRE_NOTHROW(s = load_scenario(entry.path().string()));
    CHECK_FALSE(s.name.empty());
    check_round_trip(s);
  }
}
