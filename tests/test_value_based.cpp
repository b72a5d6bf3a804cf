// Value-based learners for a discrete action set (DQN, tabular Q-learning and SARSA) and the
// helpers they share (learners/tabular.hpp): discretisation, epsilon schedules and number
// lists worked by hand, TD updates worked by hand, determinism, bit-exact checkpoint resume,
// and learning on the Gymnasium CartPole-v1 twin with a test-local env loop.
// GCC 12 false positive in its own AVX-512 intrinsics (GCC bug 105593) under -march=native.
#if defined(__GNUC__) && !defined(__clang__)  // clang has no such warning
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "core/config_error.hpp"
#include "learners/number_list.hpp"
#include "learners/q_learning.hpp"
#include "learners/registry.hpp"
#include "learners/sarsa.hpp"
#include "learners/specs.hpp"
#include "learners/tabular.hpp"
#include "results/train/train_run.hpp"
#include "scenarios/scenario.hpp"
#include "tests/learner_harness.hpp"

using namespace rlx;
using rlx::test::EnvLoop;
using rlx::test::Values;

namespace {

const Scenario& cartpole() { return test::shipped_scenario("cartpole/gym.yaml"); }

// obs 4, two actions, dt 0.02.
LearnerContext cartpole_ctx(long total_steps = 100000) {
  return test::scenario_context(cartpole(), total_steps);
}

std::unique_ptr<Learner> make(const std::string& type, Values values, std::uint64_t seed,
                              const LearnerContext& ctx = cartpole_ctx()) {
  return test::build_learner(type, std::move(values), ctx, seed);
}

// scenarios/cartpole/gym_q_learning.yaml's table: only the pole's angle and rate are cut
// (the classic 1 x 1 x 6 x 12 boxes). SARSA, being on-policy, needs the slower epsilon decay
// 0.99 (with 0.97 three of six seeds settled at 150-200; with 0.99 six of six reach 500).
Values cartpole_table(const std::string& type = "q_learning") {
  return {{"bins", "[1, 1, 6, 12]"},
          {"low", "[-2.4, -3, -0.21, -3]"},
          {"high", "[2.4, 3, 0.21, 3]"},
          {"learning_rate", "0.5"},
          {"learning_rate_final", "0.05"},
          {"learning_rate_decay", "0.99"},
          {"exploration_decay", type == "sarsa" ? "0.99" : "0.97"},
          {"exploration_final_eps", "0.0"},
          {"gamma", "0.999"}};
}

// RL Zoo's CartPole-v1 DQN hyperparameters (rl-baselines3-zoo hyperparams/dqn.yml).
Values zoo_dqn() {
  return {{"learning_rate", "2.3e-3"},
          {"batch_size", "64"},
          {"buffer_size", "100000"},
          {"learning_starts", "1000"},
          {"gamma", "0.99"},
          {"target_update_interval", "10"},
          {"train_freq", "256"},
          {"gradient_steps", "128"},
          {"exploration_fraction", "0.16"},
          {"exploration_final_eps", "0.04"},
          {"hidden", "[256, 256]"}};
}

Values tiny_dqn() {
  return {{"hidden", "[16, 16]"},           {"batch_size", "16"},     {"buffer_size", "300"},
          {"learning_starts", "50"},        {"train_freq", "4"},      {"gradient_steps", "2"},
          {"target_update_interval", "37"}, {"learning_rate", "1e-3"}};
}

Values tiny(const std::string& type) {
  if (type == "dqn") return tiny_dqn();
  return cartpole_table(type);
}

tabular::QTable table_of(const Learner& l, long rows, long cols) {
  TensorStore s;
  l.save(s);
  tabular::QTable q(rows, cols);
  LoadVisitor v(s);
  tabular::visit_table(v, "q_table", q);
  return q;
}

using RunResult = test::LearningRun;

RunResult run_cartpole(const std::string& type, const Values& values, std::uint64_t seed,
                       long steps, long eval_every, int eval_episodes, double threshold) {
  return test::train_with_evaluations(cartpole(), type, values, cartpole_ctx(steps), seed,
                                      {steps, eval_every, eval_episodes, threshold});
}

}  // namespace

// ---- Shared helpers, by hand ---------------------------------------------------------------

TEST_CASE("Discretiser maps observations to row-major cells with open edge cells",
          "[unit][tabular]") {
  tabular::Discretiser d({4, 1, 3}, {-2.0, -1.0, 0.0}, {2.0, 1.0, 3.0});
  CHECK(d.n_cells() == 12);
  CHECK(d.cell(0, -2.0) == 0);
  CHECK(d.cell(0, -1.01) == 0);
  CHECK(d.cell(0, -0.99) == 1);
  CHECK(d.cell(0, 0.0) == 2);
  CHECK(d.cell(0, 1.99) == 3);
  CHECK(d.cell(0, 2.0) == 3);   // the upper edge belongs to the last cell
  CHECK(d.cell(0, 50.0) == 3);  // outside: the edge cells
  CHECK(d.cell(0, -50.0) == 0);
  CHECK(d.cell(0, std::nan("")) == 0);
  CHECK(d.cell(1, 123.0) == 0);  // one bin: ignored
  CHECK(d.cell(2, 2.5) == 2);
  // Row = c0 * (1 * 3) + c1 * 3 + c2.
  const float obs[3] = {0.5f, 9.0f, 1.5f};  // cells 2, 0, 1
  CHECK(d.row(obs) == 2 * 3 + 0 * 3 + 1);
  CHECK_THROWS_AS(tabular::Discretiser({2}, {1.0}, {1.0}), std::invalid_argument);
  CHECK_THROWS_AS(tabular::Discretiser({2, 2}, {0.0}, {1.0}), std::invalid_argument);
}

TEST_CASE("Epsilon schedules: SB3's linear fraction and per-episode exponential decay",
          "[unit][tabular]") {
  tabular::EpsilonSchedule lin;
  lin.kind = tabular::EpsilonKind::kLinear;
  lin.initial = 1.0;
  lin.final_eps = 0.05;
  lin.fraction = 0.1;
  lin.total_steps = 1000;
  CHECK(lin.value(0, 0) == 1.0);
  CHECK(lin.value(50, 7) == Approx(1.0 - 0.5 * 0.95));  // halfway along the 100-step ramp
  CHECK(lin.value(100, 0) == Approx(0.05));
  CHECK(lin.value(101, 0) == 0.05);
  CHECK(lin.value(1000, 0) == 0.05);
  tabular::EpsilonSchedule ex;
  ex.kind = tabular::EpsilonKind::kExponentialPerEpisode;
  ex.initial = 1.0;
  ex.decay = 0.97;
  ex.final_eps = 0.01;
  CHECK(ex.value(12345, 0) == 1.0);
  CHECK(ex.value(0, 10) == Approx(std::pow(0.97, 10)));
  CHECK(ex.value(0, 1000) == 0.01);  // the floor
}

TEST_CASE("Number lists are read from text with constant expressions", "[unit][tabular]") {
  const auto v = parse_number_list("[-2.4, -pi/15, 3e-1,  7 ]", "learner.low");
  REQUIRE(v.size() == 4);
  CHECK(v[0] == -2.4);
  CHECK(v[1] == Approx(-M_PI / 15));
  CHECK(v[2] == 0.3);
  CHECK(v[3] == 7.0);
  CHECK_THROWS_AS(parse_number_list("2", "learner.high"), ConfigError);
  CHECK_THROWS_WITH(parse_number_list("[1, x]", "learner.low"), Catch::Contains("'x'"));
}

TEST_CASE("Tabular learners check bins, low and high against the observation", "[unit][tabular]") {
  for (const std::string type : {"q_learning", "sarsa"}) {
    CAPTURE(type);
    Values v = cartpole_table();
    v[0].second = "[1, 6, 12]";  // 3 entries for 4 observations
    CHECK_THROWS_WITH(make(type, v, 1), Catch::Contains("bins"));
    Values w = cartpole_table();
    w[2].second = "[2.4, -3, 0.21, 2]";  // high < low in entry 1
    CHECK_THROWS_WITH(make(type, w, 1), Catch::Contains("high"));
    LearnerContext continuous = cartpole_ctx();
    continuous.n_actions = 0;
    CHECK_THROWS_AS(make(type, cartpole_table(), 1, continuous), ConfigError);
    Values s = cartpole_table();
    s.push_back({"exploration_schedule", "cosine"});
    // The error names the option and its valid schedules.
    try {
      make(type, s, 1);
      FAIL("an unknown exploration schedule was accepted");
    } catch (const ConfigError& e) {
      CHECK(e.key() == "learner.exploration_schedule");
      CHECK_THAT(e.what(), Catch::Contains("cosine") && Catch::Contains("exponential_per_episode"));
    }
  }
}

// ---- TD updates, by hand ---------------------------------------------------------------------

namespace {
// One transition of a 1-D observation in [0, 1] cut in 2 cells, two actions.
struct Feed {
  Learner& l;
  void operator()(float s, int a, float r, float s2, bool term, bool trunc = false) {
    Eigen::MatrixXf obs(1, 1), next(1, 1), act(1, 1);
    Eigen::VectorXf rew(1);
    obs(0, 0) = s;
    next(0, 0) = s2;
    act(0, 0) = static_cast<float>(a);
    rew(0) = r;
    std::vector<std::uint8_t> te = {static_cast<std::uint8_t>(term)},
                              tr = {static_cast<std::uint8_t>(trunc)};
    l.observe({&obs, &act, &rew, &next, &te, &tr});
    Rng rng(0);
    LearnerMetrics m;
    REQUIRE(l.update(rng, m));
  }
};
LearnerContext line_ctx() {
  LearnerContext ctx;
  ctx.obs_dim = 1;
  ctx.act_dim = 1;
  ctx.n_actions = 2;
  ctx.total_steps = 100;
  return ctx;
}
Values line_values() {
  return {{"bins", "[2]"},
          {"low", "[0]"},
          {"high", "[1]"},
          {"learning_rate", "0.5"},
          {"gamma", "0.9"},
          {"exploration_initial_eps", "0"},
          {"exploration_final_eps", "0"}};
}
}  // namespace

TEST_CASE("Q-learning update worked by hand (Sutton & Barto eq. 6.8)", "[unit][q_learning]") {
  auto l = make("q_learning", line_values(), 1, line_ctx());
  Feed feed{*l};
  feed(0.25f, 1, 1.0f, 0.75f, false);        // Q(0,1) = 0.5 (1 + 0.9 max Q(1,.) = 0) = 0.5
  feed(0.75f, 0, 2.0f, 0.25f, false);        // Q(1,0) = 0.5 (2 + 0.9 * 0.5) = 1.225
  feed(0.25f, 1, 0.0f, 0.9f, true);          // terminal: Q(0,1) = 0.5 + 0.5 (0 - 0.5) = 0.25
  feed(0.75f, 1, 1.0f, 0.75f, false, true);  // truncated: bootstraps, 0.5 (1 + 0.9 * 1.225)
  const auto q = table_of(*l, 2, 2);
  CHECK(q(0, 0) == 0.0);
  CHECK(q(0, 1) == Approx(0.25));
  CHECK(q(1, 0) == Approx(1.225));
  CHECK(q(1, 1) == Approx(0.5 * (1.0 + 0.9 * 1.225)));
  // Greedy actions follow the table.
  Eigen::MatrixXf obs(1, 2), act;
  obs << 0.1f, 0.9f;
  l->act_greedy(obs, act);
  CHECK(act(0, 0) == 1.0f);
  CHECK(act(0, 1) == 0.0f);
  CHECK(q_learning_target(q, 1, 1.0, 0.9, false) == Approx(1.0 + 0.9 * std::max(q(1, 0), q(1, 1))));
}

TEST_CASE("SARSA update worked by hand and takes the action it bootstrapped from",
          "[unit][sarsa]") {
  // epsilon = 1: a' is uniform, so the target uses Q(s', a') for the DRAWN a', not the max.
  Values v = line_values();
  v[5].second = "1";
  v[6].second = "1";
  v.push_back({"q_init", "0"});
  auto l = make("sarsa", v, 1, line_ctx());
  Feed feed{*l};
  feed(0.25f, 1, 1.0f, 0.75f, false);  // Q(0,1) = 0.5
  feed(0.75f, 0, 2.0f, 0.25f, false);  // Q(1,0) = 0.5 (2 + 0.9 Q(0, a')), a' uniform
  const auto q = table_of(*l, 2, 2);
  CHECK(q(0, 1) == Approx(0.5));
  const bool took_1 = q(1, 0) == Approx(0.5 * (2.0 + 0.9 * 0.5));
  const bool took_0 = q(1, 0) == Approx(1.0);
  CHECK((took_0 || took_1));
  // act() in s' = 0.25 (row 0) returns exactly that a', whatever its own draws would be.
  Eigen::MatrixXf obs(1, 1), act;
  obs(0, 0) = 0.25f;
  Rng rng(99);
  l->act(obs, rng, act);
  CHECK(act(0, 0) == (took_1 ? 1.0f : 0.0f));
  CHECK(sarsa_target(q, 0, 1, 2.0, 0.9, false) == Approx(2.0 + 0.9 * 0.5));
  CHECK(sarsa_target(q, 0, 1, 2.0, 0.9, true) == 2.0);
}

TEST_CASE("Value-based specs carry SB3 names and defaults", "[unit][dqn]") {
  const LearnerSpec& s = find_learner("dqn");
  CHECK_FALSE(s.continuous_actions);
  const auto def = [&](const std::string& n) {
    for (const auto& p : s.params)
      if (p.name == n) return p.default_value;
    FAIL("no hyperparameter " << n);
    return std::string();
  };
  CHECK(def("learning_rate") == "1e-4");
  CHECK(def("buffer_size") == "1000000");
  CHECK(def("learning_starts") == "100");
  CHECK(def("batch_size") == "32");
  CHECK(def("tau") == "1.0");
  CHECK(def("gamma") == "0.99");
  CHECK(def("train_freq") == "4");
  CHECK(def("gradient_steps") == "1");
  CHECK(def("target_update_interval") == "10000");
  CHECK(def("exploration_fraction") == "0.1");
  CHECK(def("exploration_initial_eps") == "1.0");
  CHECK(def("exploration_final_eps") == "0.05");
  CHECK(def("max_grad_norm") == "10");
  CHECK(def("loss") == "huber");
  CHECK(def("hidden") == "[64, 64]");
  CHECK(def("double_q") == "false");
  CHECK_FALSE(find_learner("q_learning").continuous_actions);
  CHECK_FALSE(find_learner("sarsa").continuous_actions);
  LearnerContext continuous = cartpole_ctx();
  continuous.n_actions = 0;
  CHECK_THROWS_AS(make("dqn", {}, 1, continuous), ConfigError);
}

TEST_CASE("DQN acts uniformly during warm-up, then epsilon-greedily with valid indices",
          "[unit][dqn]") {
  auto l = make("dqn", tiny_dqn(), 3);
  EnvLoop loop(cartpole(), 4);
  Rng rng(5);
  int counts[2] = {0, 0};
  for (int t = 0; t < 50; ++t) {
    loop.step(*l, rng);
    const float a = loop.actions(0, 0);
    REQUIRE((a == 0.0f || a == 1.0f));
    ++counts[static_cast<int>(a)];
  }
  CHECK(counts[0] > 10);
  CHECK(counts[1] > 10);
  // Greedy actions are indices too, for a batch of observations.
  Eigen::MatrixXf obs = Eigen::MatrixXf::Random(4, 7) * 0.1f, act;
  l->act_greedy(obs, act);
  REQUIRE(act.rows() == 1);
  REQUIRE(act.cols() == 7);
  for (int j = 0; j < 7; ++j) CHECK((act(0, j) == 0.0f || act(0, j) == 1.0f));
}

TEST_CASE("DQN hard target updates copy the online net every target_update_interval steps",
          "[unit][dqn]") {
  Values v = tiny_dqn();
  v.push_back({"double_q", "true"});
  auto l = make("dqn", v, 8);
  EnvLoop loop(cartpole(), 9);
  Rng rng(10);
  // 37 is the interval: after 74 steps the target was copied at step 74, and the online net
  // has not trained since (train_freq 4: the last update was at step 72).
  loop.train(*l, rng, 74);
  TensorStore s;
  l->save(s);
  CHECK(s.at("q_net.0.weight").bytes == s.at("q_net_target.0.weight").bytes);
  // Updates at steps 52, 56, ..., 72 (num_timesteps > 50), 2 gradient steps each.
  CHECK(s.get_int("counters.n_updates") == 2 * ((72 - 52) / 4 + 1));
  loop.train(*l, rng, 2);  // step 76 trains: the nets differ until step 111
  TensorStore s2;
  l->save(s2);
  CHECK(s2.at("q_net.0.weight").bytes != s2.at("q_net_target.0.weight").bytes);
  CHECK(s2.at("q_net_target.0.weight").bytes == s.at("q_net_target.0.weight").bytes);
}

TEST_CASE("Value-based learners are deterministic for a seed", "[unit][dqn][tabular]") {
  for (const std::string type : {"dqn", "q_learning", "sarsa"}) {
    CAPTURE(type);
    TensorStore out[2];
    for (auto& o : out) {
      auto l = make(type, tiny(type), 11);
      EnvLoop loop(cartpole(), 12);
      Rng rng(13);
      loop.train(*l, rng, 400);
      l->save(o);
    }
    CHECK(test::store_difference(out[0], out[1]) == "");
  }
}

TEST_CASE("Value-based checkpoint round trip continues bit for bit", "[unit][dqn][tabular]") {
  for (const std::string type : {"dqn", "q_learning", "sarsa"}) {
    CAPTURE(type);
    auto a = make(type, tiny(type), 21);
    auto b = make(type, tiny(type), 777);  // other init: load must overwrite everything
    EnvLoop loop(cartpole(), 22);
    Rng rng_a(23);
    // 330 steps: past learning_starts and past the 300-slot buffer wrap; mid-episode. Then
    // both continue 300 steps in lockstep on the same env: every action must agree exactly.
    const TensorStore store = test::check_lockstep_resume(loop, *a, rng_a, *b, 330, 300);

    // A tensor missing or of the wrong size is named.
    const std::string key = type == "dqn" ? "q_net_opt.v" : "q_table";
    TensorStore broken = store;
    broken.tensors().erase(key);
    auto c = make(type, tiny(type), 5);
    CHECK_THROWS_WITH(c->load(broken), Catch::Contains(key));
    Values other = tiny(type);
    if (type == "dqn") {
      other[0].second = "[17, 16]";
      auto wider = make(type, other, 5);
      CHECK_THROWS_WITH(wider->load(store), Catch::Contains("q_net.0.weight"));
    } else {
      other[0].second = "[1, 1, 7, 12]";
      auto wider = make(type, other, 5);
      CHECK_THROWS_WITH(wider->load(store), Catch::Contains("q_table"));
    }
  }
}

// ---- Learning ------------------------------------------------------------------------------

// Default-suite checks (fixed seed 0, well under a second each). A random policy scores
// about 22; measured: Q-learning and SARSA hold 500 from 30k-40k steps on (seeds 0-5),
// DQN with 64-64 nets peaks at 250-350 within 30k steps (seeds 0-2).
TEST_CASE("Q-learning and SARSA learn to balance Gymnasium CartPole", "[learning][tabular]") {
  for (const std::string type : {"q_learning", "sarsa"}) {
    const RunResult r = run_cartpole(type, cartpole_table(type), 0, 60000, 10000, 20, 195);
    std::printf("%s seed 0 (60k steps): final %.1f best %.1f first >= 195 at %ld (%.0f steps/s)\n",
                type.c_str(), r.final_return, r.best_return, r.first_step_reaching,
                60000 / r.seconds);
    CAPTURE(type, r.final_return, r.best_return);
    CHECK(r.final_return >= 195);
  }
}

TEST_CASE("DQN learns to balance Gymnasium CartPole", "[learning][dqn]") {
  Values v = zoo_dqn();
  v.back().second = "[64, 64]";
  const RunResult r = run_cartpole("dqn", v, 0, 30000, 5000, 5, 195);
  std::printf("dqn 64-64 seed 0 (30k steps): final %.1f best %.1f (%.2f s)\n", r.final_return,
              r.best_return, r.seconds);
  CHECK(r.best_return >= 200);
}

// ---- Acceptance (issue 4), through `rlx train`'s own trial runner on the shipped scenarios,
// so the figures are the ones a user gets from `rlx train SCENARIO`.

namespace {
std::vector<EvalRecord> train_evals(const std::string& scenario, std::uint64_t seed,
                                    double& wall_s) {
  const Scenario sc = load_scenario(test::scenario_path("cartpole/" + scenario));
  TrainOptions opt;
  opt.out_dir = (std::filesystem::temp_directory_path() /
                 ("rlx_test_value_based_" + std::to_string(::getpid())))
                    .string();
  const TrialOutcome out = train_trial(sc, seed, opt);
  REQUIRE(out.status == "ok");
  wall_s = out.wall_s;
  // evals.csv: steps, mean_return, std_return, success_rate, mean_length.
  std::ifstream in(out.dir + "/evals.csv");
  std::string line;
  std::getline(in, line);
  std::vector<EvalRecord> evs;
  while (std::getline(in, line)) {
    EvalRecord e;
    std::sscanf(line.c_str(), "%ld,%lf", &e.steps, &e.mean_return);
    evs.push_back(e);
  }
  std::filesystem::remove_all(opt.out_dir);
  return evs;
}
// One acceptance trial: its evaluations (REQUIRE: at least one), the first evaluation step
// whose mean return reached `threshold` (-1: none) and the trial's wall time.
struct Acceptance {
  std::vector<EvalRecord> evals;
  long first = -1;
  double wall_s = 0.0;
  double final_return() const { return evals.back().mean_return; }
};
Acceptance acceptance_trial(const std::string& scenario, std::uint64_t seed, double threshold) {
  Acceptance a;
  a.evals = train_evals(scenario, seed, a.wall_s);
  REQUIRE_FALSE(a.evals.empty());
  for (const auto& e : a.evals)
    if (e.mean_return >= threshold) {
      a.first = e.steps;
      break;
    }
  return a;
}
}  // namespace

// dqn on cartpole_gym: a mean greedy return >= 475 (10 episodes) within 100,000 steps, seeds
// 0, 1, 2 (scenarios/cartpole/gym_dqn.yaml: RL Zoo's settings and 50,000-step budget).
TEST_CASE("DQN acceptance on Gymnasium CartPole", "[slow][dqn]") {
  for (std::uint64_t seed : {0, 1, 2}) {
    const Acceptance a = acceptance_trial("gym_dqn.yaml", seed, 475);
    std::printf("dqn seed %lu: first >= 475 at %ld steps, final %.1f; %.1f s (%.0f steps/s)\n",
                static_cast<unsigned long>(seed), a.first, a.final_return(), a.wall_s,
                static_cast<double>(a.evals.back().steps) / a.wall_s);
    CAPTURE(seed, a.first, a.final_return());
    CHECK(a.first > 0);
    CHECK(a.first <= 100000);
  }
}

// q_learning on cartpole_gym: a mean greedy return >= 195, here over 100 evaluation episodes
// (the classic "solved" bar of CartPole-v0), within the 50,000 steps of
// scenarios/cartpole/gym_q_learning.yaml, and still at the end of the budget.
TEST_CASE("Q-learning acceptance on Gymnasium CartPole", "[slow][q_learning]") {
  for (std::uint64_t seed : {0, 1, 2}) {
    const Acceptance a = acceptance_trial("gym_q_learning.yaml", seed, 195);
    std::printf("q_learning seed %lu: first >= 195 at %ld steps, final %.1f; %.2f s\n",
                static_cast<unsigned long>(seed), a.first, a.final_return(), a.wall_s);
    CAPTURE(seed, a.first, a.final_return());
    CHECK(a.first > 0);
    CHECK(a.final_return() >= 195);
  }
}
