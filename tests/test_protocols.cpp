// 001 chapter 3's protocols: train.stop_when (Fig. 3.4, "train until the reward passes 350")
// with steps_to_threshold / time_to_threshold, best-of-k tables (Figs. 3.3, 3.5: "3 trainings,
// best policy kept") that keep every seed, and the mean squared final position error of an
// evaluation (Fig. 3.5); goal-reaching steps over the successful tests only (003 Table 6) and
// the kept best agent, train.keep_best (002).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/config/schema.hpp"
#include "core/io/safetensors.hpp"
#include "results/eval/eval_run.hpp"
#include "results/sweep/sweep_table.hpp"
#include "results/table/csv.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/grid.hpp"
#include "scenarios/scenario.hpp"
#include "tests/cli_helpers.hpp"

using namespace rlx;

namespace {

const std::string kQ = std::string(RLX_SOURCE_DIR) + "/scenarios/cartpole/gym_q_learning.yaml";

std::string load_error(const std::vector<std::string>& overrides) {
  try {
    load_scenario(kQ, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

nlohmann::json summary_of(const std::string& dir) {
  std::ifstream in(dir + "/seed0/summary.json");
  return nlohmann::json::parse(in);
}

std::size_t column(const CsvTable& t, const std::string& name) {
  const auto it = std::find(t.header.begin(), t.header.end(), name);
  REQUIRE(it != t.header.end());
  return static_cast<std::size_t>(it - t.header.begin());
}

// Q-learning on the Gymnasium cart-pole for 2,000 steps with `set` (--set options) into
// `dir`, then 25 greedy episodes of the final checkpoint from evaluation seed 3.
EvalOutcome train_and_evaluate(const std::string& dir, const std::string& set) {
  std::string out;
  REQUIRE(test::run_rlx("train " + kQ + " --set train.steps=2000 --set train.eval.every=0 " + set +
                            " --quiet --out " + dir,
                        out) == 0);
  EvalOptions eo;
  eo.episodes = 25;
  eo.seed = 3;
  return evaluate_checkpoint(dir + "/seed0/checkpoint.safetensors", eo);
}

}  // namespace

TEST_CASE("train.stop_when stops at the first evaluation that reaches the threshold",
          "[unit][train][stop_rule]") {
  const test::TempDir tmp("stop_rule");
  std::string out;
  const std::string common =
      " --set train.steps=12000 --set train.eval.every=500"
      " --set train.eval.episodes=5 --quiet";
  REQUIRE(test::run_rlx("train " + kQ + common + " --out " + tmp.str() + "/free", out) == 0);
  const CsvTable free = read_csv_file(tmp.str() + "/free/seed0/evals.csv");
  REQUIRE(free.rows.size() >= 6);
  // A threshold the free run first reaches somewhere in the middle, not at the first eval.
  const std::size_t ret = column(free, "mean_return");
  double threshold = 0;
  std::size_t first = 0;
  for (std::size_t i = 1; i < free.rows.size(); ++i) {
    double best_before = 0;
    for (std::size_t k = 0; k < i; ++k)
      best_before = std::max(best_before, std::stod(free.rows[k][ret]));
    if (std::stod(free.rows[i][ret]) > best_before && i >= 2) {
      threshold = std::stod(free.rows[i][ret]);
      first = i;
      break;
    }
  }
  REQUIRE(first > 0);
  const std::string rule =
      " --set 'train.stop_when={metric: mean_return, at_least: " + format_number(threshold) + "}'";
  REQUIRE(test::run_rlx("train " + kQ + common + rule + " --out " + tmp.str() + "/stop", out) == 0);
  const CsvTable stop = read_csv_file(tmp.str() + "/stop/seed0/evals.csv");
  // The stopped run is the free run's prefix up to and including that evaluation.
  REQUIRE(stop.rows.size() == first + 1);
  for (std::size_t i = 0; i <= first; ++i) CHECK(stop.rows[i] == free.rows[i]);
  const long at = std::stol(free.rows[first][column(free, "steps")]);
  const nlohmann::json s = summary_of(tmp.str() + "/stop");
  CHECK(s.at("steps").get<long>() == at);
  CHECK(s.at("steps_to_threshold").get<long>() == at);
  CHECK(s.at("threshold_reached").get<int>() == 1);
  CHECK(s.at("time_to_threshold").get<double>() >= 0.0);
  CHECK(s.at("time_to_threshold").get<double>() <= s.at("wall_s").get<double>());
  // Unreachable: the budget ends the run, the threshold fields are null.
  REQUIRE(test::run_rlx("train " + kQ + common +
                            " --set 'train.stop_when={metric: mean_return, at_least: 1e9}'"
                            " --out " +
                            tmp.str() + "/never",
                        out) == 0);
  const nlohmann::json n = summary_of(tmp.str() + "/never");
  CHECK(n.at("steps").get<long>() == 12000);
  CHECK(n.at("threshold_reached").get<int>() == 0);
  CHECK(n.at("steps_to_threshold").is_null());
  CHECK(n.at("time_to_threshold").is_null());
  CHECK_FALSE(summary_of(tmp.str() + "/free").contains("steps_to_threshold"));
}

TEST_CASE("train.stop_when on train_mean_return averages the last training episodes",
          "[unit][train][stop_rule]") {
  const test::TempDir tmp("stop_rule_train");
  std::string out;
  const std::string common =
      " --set train.steps=12000 --set train.eval.every=500"
      " --set train.eval.episodes=2 --quiet";
  REQUIRE(test::run_rlx("train " + kQ + common + " --out " + tmp.str() + "/free", out) == 0);
  const CsvTable evals = read_csv_file(tmp.str() + "/free/seed0/evals.csv");
  const CsvTable eps = read_csv_file(tmp.str() + "/free/seed0/episodes.csv");
  // By hand: at each evaluation step, the mean return of the last 10 episodes ended by then.
  std::vector<double> v;
  for (const auto& row : evals.rows) {
    const long at = std::stol(row[column(evals, "steps")]);
    std::vector<double> ended;
    for (const auto& e : eps.rows)
      if (std::stol(e[column(eps, "steps")]) <= at)
        ended.push_back(std::stod(e[column(eps, "return")]));
    double sum = 0;
    const std::size_t n = std::min<std::size_t>(10, ended.size());
    for (std::size_t i = ended.size() - n; i < ended.size(); ++i) sum += ended[i];
    v.push_back(n ? sum / static_cast<double>(n) : -1.0);
  }
  std::size_t first = 0;
  for (std::size_t i = 2; i < v.size() && first == 0; ++i)
    if (v[i] > *std::max_element(v.begin(), v.begin() + static_cast<long>(i))) first = i;
  REQUIRE(first > 0);
  const std::string rule =
      " --set 'train.stop_when={metric: train_mean_return, window: 10, at_least: " +
      format_number(v[first]) + "}'";
  REQUIRE(test::run_rlx("train " + kQ + common + rule + " --out " + tmp.str() + "/stop", out) == 0);
  const nlohmann::json s = summary_of(tmp.str() + "/stop");
  CHECK(s.at("steps_to_threshold").get<long>() ==
        std::stol(evals.rows[first][column(evals, "steps")]));
}

TEST_CASE("train.stop_when is checked when read and round-trips", "[unit][loader][stop_rule]") {
  CHECK_THAT(load_error({"train.stop_when={metric: mean_return}"}),
             Catch::Contains("missing required key 'at_least'"));
  CHECK_THAT(load_error({"train.stop_when={metric: mean_retrun, at_least: 1}"}),
             Catch::Contains("did you mean 'mean_return'"));
  CHECK_THAT(load_error({"train.stop_when={metric: success_rate, at_least: 0.9}"}),
             Catch::Contains("success_rate needs env.success_if"));
  CHECK_THAT(load_error({"train.stop_when={at_least: 100}", "train.eval.every=0"}),
             Catch::Contains("train.eval.every"));
  const Scenario s = load_scenario(kQ, {"train.stop_when={at_least: 195}"});
  CHECK(s.train.stop_when.metric == "mean_return");  // the default metric
  CHECK(s.train.stop_when.at_least == 195);
  const Scenario back = load_scenario_text(scenario_to_yaml(s), "resolved.yaml");
  CHECK(back.train.stop_when == s.train.stop_when);
  // Without a rule the resolved text has no stop_when (old configs keep their bytes).
  CHECK(scenario_to_yaml(load_scenario(kQ)).find("stop_when") == std::string::npos);
}

TEST_CASE("a grid's stop-rule metrics need train.stop_when", "[unit][sweep][stop_rule]") {
  const test::TempDir tmp("stop_grid");
  const std::string path = tmp.str() + "/grid.yaml";
  std::ofstream(path) << "name: g\nbase: " << kQ
                      << "\ngrid: {learner.learning_rate: [0.5]}\nseeds: 1\n"
                         "metrics: [train.steps_to_threshold]\n";
  try {
    load_grid(path);
    FAIL("expected a ScenarioError");
  } catch (const ScenarioError& e) {
    CHECK_THAT(e.what(), Catch::Contains("needs train.stop_when"));
  }
  const Grid g = load_grid(path, {"train.stop_when={at_least: 100}"});
  REQUIRE(g.metrics.size() == 1);
  CHECK_FALSE(g.metrics[0].is_time());
  std::ofstream(path) << "name: g\nbase: " << kQ
                      << "\ngrid: {learner.learning_rate: [0.5]}\nseeds: 1\n"
                         "metrics: [train.time_to_threshold]\n";
  CHECK(load_grid(path, {"train.stop_when={at_least: 100}"}).metrics[0].is_time());
}

TEST_CASE("table.best picks each setting's best trial and keeps every seed's statistics",
          "[unit][sweep][best_of]") {
  SweepTableInput in;
  in.title = "best of 3";
  in.keys = {"algo"};
  in.settings = {{"ppo"}, {"sac"}};
  in.metrics = {"ret", "err"};
  const double nan = std::nan("");
  // ppo: seeds 0, 1, 2; sac: seeds 0 and 2 (seed 1 failed), seed 2 without an err value.
  in.trial_seeds = {{0, 1, 2}, {0, 2}};
  in.trial_values = {{{10, 0.3}, {30, 0.2}, {20, 0.1}}, {{5, 0.4}, {7, nan}}};
  in.values = {{{10, 30, 20}, {0.3, 0.2, 0.1}}, {{5, 7}, {0.4}}};
  in.trials = {3, 3};
  in.failed = {0, 1};
  in.best_by = "ret";
  const CsvTable t = parse_csv(build_sweep_tables(in).csv, "table.csv");
  REQUIRE(t.rows.size() == 2);
  // The highest ret: ppo seed 1 (30, err 0.2), sac seed 2 (7, err undefined).
  CHECK(t.rows[0][column(t, "best.seed")] == "1");
  CHECK(t.rows[0][column(t, "ret.best")] == "30");
  CHECK(t.rows[0][column(t, "err.best")] == "0.2");
  CHECK(t.rows[1][column(t, "best.seed")] == "2");
  CHECK(t.rows[1][column(t, "ret.best")] == "7");
  CHECK(t.rows[1][column(t, "err.best")].empty());
  // Every seed still counts in the mean, n, min and max.
  CHECK(t.rows[0][column(t, "ret.mean")] == "20");
  CHECK(t.rows[0][column(t, "ret.n")] == "3");
  CHECK(t.rows[0][column(t, "ret.min")] == "10");
  CHECK(t.rows[0][column(t, "ret.max")] == "30");

  in.best_by = "err";  // lowest err wins; a trial without err is no candidate
  in.best_lowest = true;
  const CsvTable m = parse_csv(build_sweep_tables(in).csv, "table.csv");
  CHECK(m.rows[0][column(m, "best.seed")] == "2");
  CHECK(m.rows[0][column(m, "ret.best")] == "20");
  CHECK(m.rows[1][column(m, "best.seed")] == "0");
  CHECK(build_sweep_tables(in).md.find("(best)") != std::string::npos);

  in.best_by = "nope";
  CHECK_THROWS_WITH(build_sweep_tables(in), Catch::Contains("'nope' is not a metric"));
  in.best_by.clear();  // without table.best the layout is unchanged
  CHECK(build_sweep_tables(in).csv.find("best") == std::string::npos);
}

TEST_CASE("a sweep with table.best reports the best seed beside all of them",
          "[unit][sweep][best_of]") {
  const test::TempDir tmp("best_sweep");
  const std::string grid = tmp.str() + "/grid.yaml";
  std::ofstream(grid) << "name: best\nbase: " << kQ
                      << "\nset: {train.steps: 3000, train.eval: {every: 1000, episodes: 3}}\n"
                         "grid: {learner.learning_rate: [0.5, 0.1]}\nseeds: 3\n"
                         "metrics: [best_eval.mean_return, train.episodes]\n"
                         "table: {best: {by: best_eval.mean_return, pick: max}}\n";
  std::string out;
  REQUIRE(test::run_rlx("sweep " + grid + " --jobs 2 --quiet --out " + tmp.str() + "/out", out) ==
          0);
  const CsvTable r = read_csv_file(tmp.str() + "/out/results.csv");
  const CsvTable t = read_csv_file(tmp.str() + "/out/table.csv");
  REQUIRE(r.rows.size() == 6);  // every seed's row is kept
  REQUIRE(t.rows.size() == 2);
  for (const auto& row : t.rows) {
    const std::string lr = row[column(t, "learner.learning_rate")];
    double best = -1e300;
    std::string seed, episodes;
    for (const auto& rr : r.rows) {
      if (rr[column(r, "learner.learning_rate")] != lr) continue;
      const double v = std::stod(rr[column(r, "best_eval.mean_return")]);
      if (v > best) {
        best = v;
        seed = rr[column(r, "seed")];
        episodes = rr[column(r, "train.episodes")];
      }
    }
    INFO(lr);
    CHECK(std::stod(row[column(t, "best_eval.mean_return.best")]) == best);
    CHECK(std::stod(row[column(t, "best_eval.mean_return.max")]) == best);
    CHECK(row[column(t, "best.seed")] == seed);
    CHECK(row[column(t, "train.episodes.best")] == episodes);  // the same trial's value
  }
}

TEST_CASE("mean_sq_final_error is the mean of the squared final errors", "[unit][eval][metrics]") {
  const test::TempDir tmp("final_mse");
  // A signed error, so squaring is not the identity on |e|.
  const EvalOutcome ev = train_and_evaluate(tmp.str(), "--set env.error=x");
  const CsvTable rows = parse_csv(ev.csv, "eval.csv");
  REQUIRE(rows.rows.size() == 25);
  double sq = 0, sum = 0;
  bool signs_differ = false;
  double first = 0;
  for (std::size_t i = 0; i < rows.rows.size(); ++i) {
    const double e = std::stod(rows.rows[i][column(rows, "final_error")]);
    sq += e * e;
    sum += e;
    if (i == 0) first = e;
    signs_differ = signs_differ || (e * first < 0);
  }
  CHECK(signs_differ);  // the data exercise the square, not just |e|
  CHECK(ev.mean_final_error == Approx(sum / 25));
  CHECK(ev.mean_sq_final_error == Approx(sq / 25).epsilon(1e-12));
  CHECK(ev.rms_final_error == Approx(std::sqrt(sq / 25)).epsilon(1e-12));
}

TEST_CASE("cart-pole encoders at the resolutions of fig_3_6_9 quantise and differentiate",
          "[unit][env][sensors]") {
  // 001 Fig. 3.7: positions quantised (4096 counts/rev, 0.1 mm), velocities by differencing
  // the quantised positions. Invariants: every measured position is a whole number of counts,
  // and the measured velocity differs from the true mean velocity over the step,
  // (p_k - p_k-1)/dt, by at most one count per dt (each reading is within half a count).
  const double kTheta = 2 * M_PI / 4096, kX = 1e-4, dt = 0.02;
  const Scenario s = load_scenario(
      std::string(RLX_SOURCE_DIR) + "/scenarios/cartpole/swingup.yaml",
      {"env.init.x=-0.5", "env.init.theta=3", "env.init.omega=0.4",
       "env.sensors=[{type: encoder, variable: theta, resolution: 2*pi/4096, velocity: omega}, "
       "{type: encoder, variable: x, resolution: 1.0e-4, velocity: v}]"});
  auto env = make_env(s);
  Rng rng(3);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim()));
  env->reset(rng, obs.data());
  CHECK(obs[1] == 0.0);  // no earlier reading: velocities start at 0
  CHECK(obs[4] == 0.0);
  double prev_x = env->state()[0], prev_theta = env->state()[2];
  double max_dev = 0;
  for (int k = 0; k < 50; ++k) {
    const double u = 0.8 * std::sin(0.3 * k);  // normalised action in [-1, 1]
    env->step(&u, rng, obs.data());
    const double x = env->state()[0], theta = env->state()[2];
    const double qx = obs[0] / kX, qt = std::atan2(obs[3], obs[2]) / kTheta;
    CHECK(std::abs(qx - std::round(qx)) < 1e-6);
    CHECK(std::abs(qt - std::round(qt)) < 1e-3);  // atan2 of cos/sin of a multiple
    CHECK(std::abs(obs[1] - (x - prev_x) / dt) <= kX / dt + 1e-9);
    CHECK(std::abs(obs[4] - (theta - prev_theta) / dt) <= kTheta / dt + 1e-9);
    max_dev = std::max(max_dev, std::abs(obs[4] - env->state()[3]));
    prev_x = x;
    prev_theta = theta;
  }
  CHECK(max_dev > 0.0);  // the measured rate is not the true one: the noise Fig. 3.7 shows
}

TEST_CASE("mean_steps_to_goal_reached averages the episodes that reached the goal only",
          "[unit][eval][metrics]") {
  const test::TempDir tmp("steps_reached");
  // A goal that some episodes reach (the cart strays 0.8 m) and some do not.
  const EvalOutcome ev = train_and_evaluate(tmp.str(), "--set 'env.success_if=abs(x) > 0.8'");
  const CsvTable rows = parse_csv(ev.csv, "eval.csv");
  REQUIRE(rows.rows.size() == 25);
  double reached_sum = 0, all_sum = 0;
  int reached = 0;
  for (const auto& row : rows.rows) {
    const double steps = std::stod(row[column(rows, "steps_to_goal")]);
    const double length = std::stod(row[column(rows, "length")]);
    all_sum += steps;
    // An episode that never reached it counts env.max_steps (500), past its own end.
    if (steps <= length) {
      reached_sum += steps;
      ++reached;
    }
  }
  INFO("episodes that reached the goal: " << reached);
  REQUIRE(reached > 0);
  REQUIRE(reached < 25);  // both kinds, so the two means differ
  CHECK(ev.mean_steps_to_goal == Approx(all_sum / 25).epsilon(1e-12));
  CHECK(ev.mean_steps_to_goal_reached == Approx(reached_sum / reached).epsilon(1e-12));
  CHECK(ev.mean_steps_to_goal_reached < ev.mean_steps_to_goal);
}

TEST_CASE("train.keep_best keeps the agent of the best evaluation without changing training",
          "[unit][train][keep_best]") {
  const test::TempDir tmp("keep_best");
  const std::string set =
      " --set train.steps=6000 --set 'train.eval={every: 500, episodes: 3}' --set "
      "'train.seeds=[0]' --quiet";
  std::string out;
  REQUIRE(test::run_rlx("train " + kQ + set + " --out " + tmp.str() + "/plain", out) == 0);
  REQUIRE(test::run_rlx(
              "train " + kQ + set + " --set train.keep_best=true --out " + tmp.str() + "/best",
              out) == 0);
  const std::string plain = tmp.str() + "/plain/seed0", best = tmp.str() + "/best/seed0";
  CHECK_FALSE(std::filesystem::exists(plain + "/checkpoint_best.safetensors"));
  // Stopping at each new best to save it leaves the run itself as it was.
  CHECK(test::read_file(best + "/evals.csv") == test::read_file(plain + "/evals.csv"));
  CHECK(test::read_file(best + "/episodes.csv") == test::read_file(plain + "/episodes.csv"));

  // The kept agent is the one of the first evaluation with the highest mean return.
  const CsvTable evals = read_csv_file(best + "/evals.csv");
  REQUIRE(evals.rows.size() == 12);
  std::size_t argmax = 0;
  for (std::size_t i = 1; i < evals.rows.size(); ++i)
    if (std::stod(evals.rows[i][1]) > std::stod(evals.rows[argmax][1])) argmax = i;
  INFO("best evaluation at step " << evals.rows[argmax][0]);
  REQUIRE(argmax + 1 < evals.rows.size());  // not the final agent, so the files differ
  const TensorStore kept = load_safetensors(best + "/checkpoint_best.safetensors");
  CHECK(kept.metadata().at("rlx.best_eval_step") == evals.rows[argmax][0]);
  CHECK(kept.metadata().at("rlx.step") == evals.rows[argmax][0]);
  CHECK(std::stod(kept.metadata().at("rlx.best_eval_mean_return")) ==
        Approx(std::stod(evals.rows[argmax][1])).epsilon(1e-12));
  CHECK(test::read_file(best + "/checkpoint_best.safetensors") !=
        test::read_file(best + "/checkpoint.safetensors"));
  // rlx eval reads it like any checkpoint.
  REQUIRE(test::run_rlx("eval " + best + "/checkpoint_best.safetensors --episodes 2", out) == 0);
  CHECK_THAT(out, Catch::Contains("after " + evals.rows[argmax][0] + " steps"));
}
