// env.disturbances (impulses, input disturbances) and the sensor faults drop and freeze,
// checked against what the undisturbed plant does with the disturbance put in by hand, against
// exact solutions of a frictionless free mass, and through the scenario files, the resolved
// config, checkpoints and the rlx binary (simulate, train, eval).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "core/config_error.hpp"
#include "core/env/env.hpp"
#include "results/eval/simulate.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"
#include "tests/double_integrator_plant.hpp"

using namespace rlx;
using Catch::Matchers::Contains;

namespace {

constexpr double kDt = 0.1;

// The frictionless free mass of tests/double_integrator_plant.hpp, |u| <= 2, observing x, v by
// default and taking the input as it is.
std::unique_ptr<Env> free_mass(EnvConfig cfg) {
  if (cfg.observe.empty()) cfg.observe = {"x", "v"};
  cfg.normalize_actions = false;
  return test::make_double_integrator_env(cfg, kDt);
}

DisturbanceConfig impulse(const std::string& var, double at, const std::string& value) {
  DisturbanceConfig d;
  d.type = "impulse";
  d.variable = var;
  d.at = at;
  d.value = parse_distribution(value);
  return d;
}

DisturbanceConfig input_offset(const std::string& value) {
  DisturbanceConfig d;
  d.type = "input";
  d.input = "u";
  d.value = parse_distribution(value);
  return d;
}

SensorConfig fault(const std::string& type, const std::string& var) {
  SensorConfig s;
  s.type = type;
  s.variable = var;
  return s;
}

// The states at t_0 .. t_n (row k = the state at t_k, as rlx simulate writes them) under
// the inputs u(k), and the observations seen at each t_k.
struct Run {
  std::vector<std::vector<double>> states, obs;
};
template <class Input>
Run roll(Env& env, int n, std::uint64_t seed, Input u) {
  Rng rng(seed);
  Run r;
  std::vector<double> o(static_cast<std::size_t>(env.obs_dim()));
  env.reset(rng, o.data());
  r.states.push_back(env.state());
  r.obs.push_back(o);
  for (int k = 0; k < n; ++k) {
    const double uk = u(k);
    env.step_input(&uk, rng, o.data());
    r.states.push_back(env.state());
    r.obs.push_back(o);
  }
  return r;
}

double zero(int) { return 0.0; }

// Rows of a CSV text (the header dropped), each split at commas.
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

std::string push_scenario() {
  return std::string(RLX_SOURCE_DIR) + "/scenarios/pendulum/push.yaml";
}

std::string error_of(const std::string& env_yaml) {
  try {
    load_scenario_text("name: t\nplant: {type: pendulum}\nenv:\n" + env_yaml, "t.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("an impulse adds its value to the state at the start of the step at t_k >= at",
          "[unit][disturbances]") {
  EnvConfig cfg;
  cfg.init = {{"v", parse_distribution("0.25")}};
  cfg.define = {{"dv", "v - prev_v"}};
  auto plain = free_mass(cfg);
  // 0.3 / 0.1 is 2.9999999999999996 in doubles: the grid tolerance still puts it at k = 3.
  cfg.disturbances = {impulse("v", 0.3, "1.5")};
  auto pushed = free_mass(cfg);
  const Run a = roll(*plain, 8, 1, zero), b = roll(*pushed, 8, 1, zero);
  for (int k = 0; k <= 8; ++k) {
    INFO("row " << k);
    // Rows 0..3 (t <= 0.3 s) show the pre-impulse state; from row 4 on v is larger by exactly
    // 1.5 and x grows by 1.5 * dt more per step.
    CHECK(b.states[k][1] == (k <= 3 ? 0.25 : 0.25 + 1.5));
    CHECK(b.obs[k] == b.states[k]);
    if (k <= 3) CHECK(b.states[k] == a.states[k]);
    if (k > 3) CHECK(b.states[k][0] == Approx(a.states[k][0] + 1.5 * kDt * (k - 3)).margin(1e-12));
  }
  // prev_v is the pre-impulse value: the step that starts at t_3 sees the whole jump.
  CHECK(pushed->vars()[pushed->vars().find("dv")] == 0.0);
  Rng rng(1);
  std::vector<double> o(2);
  pushed->reset(rng, o.data());
  const double u = 0.0;
  for (int k = 0; k < 4; ++k) pushed->step_input(&u, rng, o.data());
  CHECK(pushed->vars()[pushed->vars().find("dv")] == 1.5);
}

TEST_CASE("an impulse at 0 fires on the first step, one past the episode never",
          "[unit][disturbances]") {
  EnvConfig cfg;
  cfg.max_steps = 5;
  cfg.disturbances = {impulse("x", 0.0, "-2"), impulse("v", 100.0, "7")};
  auto env = free_mass(cfg);
  const Run r = roll(*env, 5, 0, zero);
  CHECK(r.states[0] == std::vector<double>{0.0, 0.0});
  for (int k = 1; k <= 5; ++k) CHECK(r.states[k] == std::vector<double>{-2.0, 0.0});
  // A second episode fires again.
  const Run again = roll(*env, 5, 0, zero);
  CHECK(again.states == r.states);
}

TEST_CASE("a drawn impulse takes one value per episode from the env's rng",
          "[unit][disturbances]") {
  EnvConfig cfg;
  cfg.disturbances = {impulse("v", 0.0, "uniform(1, 2)")};
  auto env = free_mass(cfg);
  const Run a = roll(*env, 3, 5, zero), b = roll(*env, 3, 5, zero), c = roll(*env, 3, 6, zero);
  Rng rng(5);
  const double expected = rng.uniform(1.0, 2.0);  // the first draw after init and goals
  CHECK(a.states[1][1] == expected);
  CHECK(a.states[3][1] == expected);
  CHECK(b.states == a.states);
  CHECK(c.states[1][1] != expected);
  CHECK(c.states[1][1] >= 1.0);
  CHECK(c.states[1][1] <= 2.0);
}

TEST_CASE("a constant input disturbance equals the undisturbed plant with the input shifted",
          "[unit][disturbances]") {
  EnvConfig cfg;
  cfg.init = {{"x", parse_distribution("0.5")}};
  auto plain = free_mass(cfg);
  cfg.disturbances = {input_offset("0.5")};
  auto disturbed = free_mass(cfg);
  // Inputs inside [-2, 1.5], read from memory so that `us[k] + 0.5` is one rounded addition
  // in both runs (no fused multiply-add).
  std::vector<double> us;
  for (int k = 0; k < 30; ++k) us.push_back(1.2 * std::sin(0.7 * k));
  auto u = [&](int k) { return us[static_cast<std::size_t>(k)]; };
  const Run a = roll(*plain, 30, 2, [&](int k) { return u(k) + 0.5; });
  const Run b = roll(*disturbed, 30, 2, u);
  CHECK(a.states == b.states);
  // The input variable keeps the controller's (clipped) input; the disturbance is unseen.
  CHECK(disturbed->input()[0] == u(29));

  // Exact solution with u = 0: x(t) = x0 + 0.5 d t^2, v = d t.
  const Run z = roll(*disturbed, 20, 2, zero);
  for (int k = 0; k <= 20; ++k) {
    const double t = k * kDt;
    CHECK(z.states[k][0] == Approx(0.5 + 0.25 * t * t).margin(1e-12));
    CHECK(z.states[k][1] == Approx(0.5 * t).margin(1e-12));
  }
}

TEST_CASE("an input disturbance is added after clipping to the actuator's bounds",
          "[unit][disturbances]") {
  EnvConfig cfg;
  cfg.disturbances = {input_offset("1")};
  auto env = free_mass(cfg);
  // The command 5 is clipped to 2, then the disturbance adds 1: v(dt) = 3 dt.
  const Run r = roll(*env, 1, 0, [](int) { return 5.0; });
  CHECK(env->input()[0] == 2.0);
  CHECK(r.states[1][1] == Approx(3.0 * kDt).margin(1e-15));
}

TEST_CASE("a stepwise input disturbance holds each value from its breakpoint's step",
          "[unit][disturbances]") {
  EnvConfig cfg;
  DisturbanceConfig d;
  d.type = "input";
  d.input = "u";
  d.steps = {{0.3, 1.0}, {0.5, 0.0}};  // 0 before 0.3 s, 1 on [0.3, 0.5), 0 after
  cfg.disturbances = {d};
  auto env = free_mass(cfg);
  const Run r = roll(*env, 8, 0, zero);
  const std::vector<double> v = {0, 0, 0, 0, 0.1, 0.2, 0.2, 0.2, 0.2};
  for (int k = 0; k <= 8; ++k) CHECK(r.states[k][1] == Approx(v[k]).margin(1e-15));
  CHECK(r.states[3][1] == 0.0);
}

TEST_CASE("dropped samples: p = 0 is the fault-free sensor, p = 1 holds the first sample",
          "[unit][disturbances]") {
  EnvConfig cfg;
  cfg.init = {{"x", parse_distribution("uniform(-1, 1)")}};
  auto accel = [](int) { return 1.0; };
  auto plain = free_mass(cfg);
  const Run truth = roll(*plain, 50, 4, accel);

  SensorConfig drop = fault("drop", "x");
  cfg.sensors = {drop};
  auto never = free_mass(cfg);
  CHECK(roll(*never, 50, 4, accel).obs == truth.obs);

  cfg.sensors[0].probability = 1.0;
  auto always = free_mass(cfg);
  const Run held = roll(*always, 50, 4, accel);
  CHECK(held.states == truth.states);  // a sensor fault never touches the plant
  for (std::size_t k = 0; k < held.obs.size(); ++k) {
    CHECK(held.obs[k][0] == truth.obs[0][0]);
    CHECK(held.obs[k][1] == truth.states[k][1]);  // v has no fault
  }
}

TEST_CASE("dropped samples are seeded: each observation is the true one or the last kept",
          "[unit][disturbances]") {
  EnvConfig cfg;
  cfg.sensors = {fault("drop", "x")};
  cfg.sensors[0].probability = 0.5;
  auto env = free_mass(cfg);
  auto accel = [](int) { return 1.0; };
  const int n = 2000;
  auto pattern = [&](std::uint64_t seed) {
    const Run r = roll(*env, n, seed, accel);
    std::vector<bool> lost;
    for (int k = 1; k <= n; ++k) {
      const double seen = r.obs[k][0];
      lost.push_back(seen != r.states[k][0]);
      // x grows every step, so a lost sample is exactly the previous observation.
      if (lost.back()) CHECK(seen == r.obs[k - 1][0]);
    }
    return lost;
  };
  const auto a = pattern(1), b = pattern(1), c = pattern(2);
  CHECK(a == b);
  CHECK(a != c);
  const auto n_lost = std::count(a.begin(), a.end(), true);
  // Binomial(2000, 0.5): mean 1000, standard deviation 22.4; this seed's count is fixed.
  CHECK(n_lost > 900);
  CHECK(n_lost < 1100);
}

TEST_CASE("a frozen sensor holds its value at from up to until, exactly on the step grid",
          "[unit][disturbances]") {
  EnvConfig cfg;
  SensorConfig freeze = fault("freeze", "x");
  freeze.from = 0.3;
  freeze.until = 0.6;
  cfg.sensors = {freeze};
  auto env = free_mass(cfg);
  const Run r = roll(*env, 10, 0, [](int) { return 1.0; });
  for (int k = 0; k <= 10; ++k) {
    INFO("row " << k);
    const bool frozen = k >= 3 && k <= 6;
    CHECK(r.obs[k][0] == (frozen ? r.states[3][0] : r.states[k][0]));
    CHECK(r.obs[k][1] == r.states[k][1]);
  }
  CHECK(r.states[4][0] != r.states[3][0]);
}

TEST_CASE("faults act on the measured value the sensors before them left", "[unit][disturbances]") {
  EnvConfig cfg;
  SensorConfig enc = fault("encoder", "x");
  enc.resolution = 0.25;
  SensorConfig drop = fault("drop", "x");
  drop.probability = 1.0;
  cfg.sensors = {enc, drop};
  cfg.init = {{"x", parse_distribution("0.3")}};
  auto env = free_mass(cfg);
  const Run r = roll(*env, 10, 0, [](int) { return 1.0; });
  for (const auto& o : r.obs) CHECK(o[0] == 0.25);  // the first quantised sample, held
}

TEST_CASE("the env's checkpoint state carries drop, freeze and drawn disturbance memory",
          "[unit][disturbances][checkpoint]") {
  EnvConfig cfg;
  cfg.init = {{"x", parse_distribution("uniform(-1, 1)")}};
  SensorConfig drop = fault("drop", "x"), freeze = fault("freeze", "v");
  drop.probability = 0.4;
  freeze.from = 1.0;
  freeze.until = 3.0;
  SensorConfig noise = fault("gaussian", "v");
  noise.sigma = 0.01;
  cfg.sensors = {drop, noise, freeze};
  cfg.disturbances = {input_offset("normal(0, 1)"), impulse("v", 1.5, "uniform(-1, 1)")};
  auto a = free_mass(cfg), b = free_mass(cfg);
  Rng ra(3), rb(99);
  std::vector<double> oa(2), ob(2);
  a->reset(ra, oa.data());
  const double u = 0.3;
  for (int k = 0; k < 12; ++k) a->step_input(&u, ra, oa.data());  // mid-freeze, before the push
  b->reset(rb, ob.data());  // other draws and another initial state
  b->load_state(a->save_state());
  rb = ra;
  for (int k = 0; k < 30; ++k) {
    a->step_input(&u, ra, oa.data());
    b->step_input(&u, rb, ob.data());
    CHECK(oa == ob);
    CHECK(a->state() == b->state());
  }
}

TEST_CASE("disturbances and faults survive the resolved config bit for bit",
          "[unit][disturbances]") {
  const Scenario s = load_scenario_text(R"yaml(name: t
plant: {type: pendulum}
env:
  sensors:
    - {type: gaussian, variable: theta, sigma: 0.01}
    - {type: drop, variable: theta, probability: 1/3}
    - {type: freeze, variable: omega, from: 0.1, until: 2/3}
  disturbances:
    - {type: impulse, variable: omega, at: 2.0, value: "uniform(-0.1, 0.1)"}
    - {type: input, input: u, value: 0.7}
    - {type: input, input: u, value: "normal(0, 0.3)"}
    - {type: input, input: u, steps: [[0, 0], [0.1, pi/10], [5, 0]]}
)yaml",
                                        "t.yaml");
  REQUIRE(s.env.disturbances.size() == 4);
  CHECK(s.env.sensors[1].probability == 1.0 / 3.0);
  CHECK(s.env.disturbances[3].steps[1] == std::pair<double, double>{0.1, M_PI / 10});
  const std::string yaml = scenario_to_yaml(s);
  const Scenario back = load_scenario_text(yaml, "config.yaml");
  CHECK(back.env == s.env);
  CHECK(scenario_to_yaml(back) == yaml);
  // An undisturbed scenario's resolved config has no disturbances key at all.
  CHECK(scenario_to_yaml(load_scenario_text("name: t\nplant: {type: pendulum}\n", "t.yaml"))
            .find("disturbances") == std::string::npos);
}

TEST_CASE("bad disturbances and faults are refused naming the key", "[unit][disturbances]") {
  CHECK_THAT(error_of("  disturbances: [{type: impulse, variable: omgea, at: 1, value: 1}]\n"),
             Contains("env.disturbances[0].variable: unknown pendulum state 'omgea' (did you "
                      "mean 'omega'?)"));
  CHECK_THAT(error_of("  disturbances: [{type: impulse, variable: omega, at: 1, valeu: 1}]\n"),
             Contains("env.disturbances[0].valeu: unknown key 'valeu' (did you mean 'value'?)"));
  CHECK_THAT(error_of("  disturbances: [{type: impulse, variable: omega, value: 1}]\n"),
             Contains("env.disturbances[0]: missing required key 'at'"));
  CHECK_THAT(error_of("  disturbances: [{type: impulse, variable: omega, at: -1, value: 1}]\n"),
             Contains("env.disturbances[0].at: -1 is out of range"));
  CHECK_THAT(error_of("  disturbances: [{type: impuls, variable: omega}]\n"),
             Contains("env.disturbances[0].type: unknown disturbance type 'impuls' (did you "
                      "mean 'impulse'?)"));
  CHECK_THAT(error_of("  disturbances: [{type: input, input: f, value: 1}]\n"),
             Contains("env.disturbances[0].input: unknown pendulum input 'f'"));
  CHECK_THAT(error_of("  disturbances: [{type: input, input: u}]\n"),
             Contains("env.disturbances[0]: an input disturbance needs exactly one of 'value' "
                      "and 'steps'"));
  CHECK_THAT(error_of("  disturbances: [{type: input, input: u, value: 1, steps: [[0, 1]]}]\n"),
             Contains("exactly one of 'value' and 'steps'"));
  CHECK_THAT(error_of("  disturbances: [{type: input, input: u, steps: [[1, 1], [0.5, 0]]}]\n"),
             Contains("env.disturbances[0].steps[1]: the time 0.5 does not follow 1"));
  CHECK_THAT(error_of("  disturbances: [{type: input, input: u, steps: [[1, 1, 2]]}]\n"),
             Contains("env.disturbances[0].steps[0]: 3 values; expected a pair"));
  CHECK_THAT(error_of("  disturbances: [{type: input, input: u, value: \"uniform(2, 1)\"}]\n"),
             Contains("env.disturbances[0].value: uniform(a, b) needs two arguments"));
  CHECK_THAT(error_of("  sensors: [{type: drop, variable: theta, probability: -0.1}]\n"),
             Contains("env.sensors[0].probability: -0.1 is out of range"));
  CHECK_THAT(error_of("  sensors: [{type: drop, variable: theta, probability: 1.5}]\n"),
             Contains("env.sensors[0].probability: 1.5 is out of range"));
  CHECK_THAT(error_of("  sensors: [{type: drop, variable: theta}]\n"),
             Contains("missing required key 'probability' of a drop sensor"));
  CHECK_THAT(error_of("  sensors: [{type: freeze, variable: theta, from: 2, until: 1}]\n"),
             Contains("env.sensors[0].until: the window ends (1 s) before it starts (2 s)"));
  CHECK_THAT(error_of("  sensors: [{type: frezee, variable: theta}]\n"),
             Contains("unknown sensor type 'frezee' (did you mean 'freeze'?)"));

  // The env checks what a hand-built config could get wrong, too.
  EnvConfig cfg;
  cfg.disturbances = {impulse("w", 1.0, "1")};
  CHECK_THROWS_AS(free_mass(cfg), ConfigError);
  cfg.disturbances = {input_offset("1")};
  cfg.disturbances[0].steps = {{0.0, 1.0}};
  CHECK_THROWS_WITH(free_mass(cfg), Contains("exactly one of value and steps"));
  cfg.disturbances.clear();
  cfg.sensors = {fault("drop", "x")};
  cfg.sensors[0].probability = -1;
  CHECK_THROWS_WITH(free_mass(cfg), Contains("must be in [0, 1]"));
}

TEST_CASE("rlx validate exits 2 on a bad disturbance and accepts the push example",
          "[unit][disturbances][cli]") {
  test::TempDir dir("dist");
  std::string out;
  CHECK(test::run_rlx("validate " + push_scenario(), out) == 0);
  CHECK(test::run_rlx("validate " + push_scenario() + " --set env.disturbances[0].variable=omgea",
                      out) == 2);
  CHECK_THAT(out, Contains("env.disturbances[0].variable"));
  CHECK_THAT(out, Contains("did you mean 'omega'?"));
  CHECK(test::run_rlx("validate " + push_scenario() + " --set env.sensors[0].probability=-0.5",
                      out) == 2);
  CHECK_THAT(out, Contains("env.sensors[0].probability"));
}

TEST_CASE("rlx simulate shows the push of the example one row after t = 2 s",
          "[unit][disturbances]") {
  // Without gravity and friction the pendulum is a free rotor: omega changes only by the push
  // and the gust, u = 0 under the zero policy.
  const Scenario s = load_scenario(
      push_scenario(), {"plant.params.g=0", "plant.params.mu=0", "env.terminate_if=[]"});
  SimulateOptions opt;
  opt.policy = "zero";
  const SimulateResult res = simulate(s, opt);
  const auto rows = csv_rows(res.csv);
  REQUIRE(rows.size() == 501);
  auto omega = [&](int k) { return std::stod(rows[static_cast<std::size_t>(k)][2]); };
  CHECK(omega(100) == 0.0);  // t_100 = 2 s: the pre-impulse state
  CHECK(omega(101) == 1.5);
  CHECK(omega(250) == 1.5);  // t_250 = 5 s: the gust starts on this step
  // 1 N m on m l^2 = 1 kg m^2 for 100 steps of 0.02 s (RK4 is exact here).
  CHECK(omega(350) == Approx(1.5 + 2.0).margin(1e-12));
  CHECK(omega(500) == Approx(3.5).margin(1e-12));
}

TEST_CASE("training and eval run the disturbed env: a knock-over ends every episode at step 6",
          "[unit][disturbances][cli]") {
  // theta jumps by 3 rad at the start of step 5 (t = 0.1 s); the step ending at t_6 sees
  // |wrap(theta)| > pi/2 and terminates, whatever the policy did in 0.1 s.
  test::TempDir dir("dist_train");
  const std::string set =
      " --set learner.type=ppo --set learner.n_steps=64 --set learner.batch_size=32"
      " --set train.steps=256 --set train.eval.every=128 --set train.eval.episodes=2"
      " --set 'env.disturbances=[{type: impulse, variable: theta, at: 0.1, value: 3}]'";
  std::string out;
  REQUIRE(test::run_rlx("train " + push_scenario() + set + " --quiet --out " + dir.str(), out) ==
          0);
  const std::string seed0 = (dir / "seed0").string();
  const auto episodes = csv_rows(test::read_file(seed0 + "/episodes.csv"));
  REQUIRE(episodes.size() >= 40);
  for (const auto& e : episodes) CHECK(e[3] == "6");
  for (const auto& e : csv_rows(test::read_file(seed0 + "/evals.csv"))) CHECK(e[4] == "6");
  CHECK_THAT(test::read_file(seed0 + "/config.yaml"), Contains("at: 0.1"));
  // The checkpoint's stored scenario carries the disturbance into rlx eval.
  REQUIRE(test::run_rlx("eval " + seed0 + "/checkpoint.safetensors --episodes 3 --out " +
                            (dir / "ev").string(),
                        out) == 0);
  const auto evals = csv_rows(test::read_file((dir / "ev" / "eval.csv").string()));
  REQUIRE(evals.size() == 3);
  for (const auto& e : evals) CHECK(e[2] == "6");
}
