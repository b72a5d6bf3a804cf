#include <catch2/catch.hpp>
#include <cmath>

#include "core/config_error.hpp"
#include "core/env/env.hpp"
#include "tests/double_integrator_plant.hpp"

using namespace rlx;

namespace {

std::unique_ptr<Env> make_test_env(const EnvConfig& cfg, double dt = 0.1) {
  return test::make_double_integrator_env(cfg, dt);
}

class ExprReward final : public RewardTerm {
 public:
  ExprReward(const std::string& f, VarTable& v) : e_(f, v) {}
  double evaluate() const override { return e_.eval(); }

 private:
  Expression e_;
};

}  // namespace

TEST_CASE("env samples init and goals, observes formulas, scales actions", "[unit][env]") {
  EnvConfig cfg;
  cfg.max_steps = 5;
  cfg.init = {{"x", parse_distribution("uniform(1, 2)")}};
  cfg.goals = {{"xd", parse_distribution("choice(-1, 1)")}};
  cfg.define = {{"e", "x - xd"}};
  cfg.observe = {"x", "v", "e", "k"};
  auto env = make_test_env(cfg);
  REQUIRE(env->obs_dim() == 4);
  Rng rng(1);
  double obs[4];
  env->reset(rng, obs);
  CHECK(obs[0] >= 1.0);
  CHECK(obs[0] < 2.0);
  CHECK(obs[1] == 0.0);
  const double xd = env->vars()[env->vars().find("xd")];
  CHECK(std::abs(xd) == 1.0);
  CHECK(obs[2] == Approx(obs[0] - xd));
  CHECK(obs[3] == 3.0);  // parameters are variables too

  // Normalised action 1 -> u = 2 (the upper bound); x after dt: x0 + 0.5 u dt^2 (exact for RK4).
  const double x0 = obs[0];
  double a = 1.0;
  StepResult r = env->step(&a, rng, obs);
  CHECK(env->input()[0] == 2.0);
  CHECK(obs[0] == Approx(x0 + 0.5 * 2.0 * 0.01));
  CHECK(obs[1] == Approx(0.2));
  CHECK_FALSE(r.done());
  // Out-of-range actions are clipped.
  a = 7.0;
  env->step(&a, rng, obs);
  CHECK(env->input()[0] == 2.0);
  CHECK(env->vars()[env->vars().find("prev_v")] == Approx(0.2));
  CHECK(env->vars()[env->vars().find("t")] == Approx(0.2));
  // Truncation at max_steps.
  for (int i = 0; i < 2; ++i) CHECK_FALSE(env->step(&a, rng, obs).done());
  r = env->step(&a, rng, obs);
  CHECK(r.truncated);
  CHECK_FALSE(r.terminated);
}

TEST_CASE("env terminates on a formula and reports success", "[unit][env]") {
  EnvConfig cfg;
  cfg.max_steps = 100;
  cfg.terminate_if = {"x > 0.5"};
  cfg.success_if = "x > 0.5";
  auto env = make_test_env(cfg);
  env->set_reward(std::make_unique<ExprReward>("-(x - prev_x)", env->vars()));
  Rng rng(0);
  double obs[2];
  env->reset(rng, obs);
  CHECK_FALSE(env->success());
  double u = 2.0;
  StepResult r;
  int n = 0;
  do {
    r = env->step_input(&u, rng, obs);
    ++n;
  } while (!r.done());
  CHECK(r.terminated);
  CHECK(env->success());
  // x(t) = t^2 with u = 2: exceeds 0.5 after t > 0.707, i.e. at step 8.
  CHECK(n == 8);
  CHECK(r.reward == Approx(-(0.8 * 0.8 - 0.7 * 0.7)));
}

TEST_CASE("encoder sensor quantises positions and differentiates them", "[unit][env]") {
  EnvConfig cfg;
  cfg.init = {{"x", parse_distribution("0.123456")}, {"v", parse_distribution("1.0")}};
  cfg.sensors = {{"encoder", "x", 0.0, 0.01, "v"}};
  cfg.observe = {"x", "v"};
  auto env = make_test_env(cfg, 0.1);
  Rng rng(0);
  double obs[2];
  env->reset(rng, obs);
  CHECK(obs[0] == Approx(0.12));
  CHECK(obs[1] == 0.0);  // no previous reading yet
  double u = 0.0;
  env->step_input(&u, rng, obs);
  // True x = 0.223456 -> 0.22; velocity (0.22 - 0.12) / 0.1 = 1.0
  CHECK(obs[0] == Approx(0.22));
  CHECK(obs[1] == Approx(1.0));
  CHECK(env->state()[0] == Approx(0.223456));  // the true state is untouched
}

TEST_CASE("gaussian sensor noise has the configured spread", "[unit][env]") {
  EnvConfig cfg;
  cfg.sensors = {{"gaussian", "x", 0.1, 0.0, ""}};
  cfg.observe = {"x"};
  auto env = make_test_env(cfg);
  Rng rng(5);
  double obs[1], sum = 0, sq = 0;
  const int N = 5000;
  for (int i = 0; i < N; ++i) {
    env->reset(rng, obs);
    sum += obs[0];
    sq += obs[0] * obs[0];
  }
  CHECK(sum / N == Approx(0.0).margin(0.01));
  CHECK(std::sqrt(sq / N) == Approx(0.1).epsilon(0.05));
}

TEST_CASE("env rejects bad formulas and names with the key at fault", "[unit][env]") {
  EnvConfig cfg;
  cfg.observe = {"x", "cos(thta)"};
  try {
    make_test_env(cfg);
    FAIL("expected ConfigError");
  } catch (const ConfigError& e) {
    CHECK(e.key() == "env.observe[1]");
  }
  EnvConfig c2;
  c2.init = {{"xx", parse_distribution("1")}};
  try {
    make_test_env(c2);
    FAIL("expected ConfigError");
  } catch (const ConfigError& e) {
    CHECK(e.key() == "env.init.xx");
    CHECK_THAT(e.what(), Catch::Contains("did you mean 'x'"));
  }
  EnvConfig c3;
  c3.goals = {{"v", parse_distribution("1")}};
  CHECK_THROWS_AS(make_test_env(c3), ConfigError);
}

TEST_CASE("a non-finite input is a failure, not a silent NaN state", "[unit][env]") {
  EnvConfig cfg;
  auto env = make_test_env(cfg);
  Rng rng(0);
  double obs[2];
  env->reset(rng, obs);
  double u = std::nan("");
  CHECK_THROWS_AS(env->step_input(&u, rng, obs), IntegrationError);
}
