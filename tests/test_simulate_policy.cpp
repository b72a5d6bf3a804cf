// `rlx simulate` with trained policies: a checkpoint drives the same rollout as `rlx eval`
// (same seed, same return and metrics), several policies start from the same state, and bad
// policies or labels exit 2 without writing anything.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "results/eval/eval_run.hpp"
#include "results/eval/simulate.hpp"
#include "results/table/csv.hpp"
#include "results/train/train_run.hpp"
#include "tests/cli_helpers.hpp"
#include "tests/learner_harness.hpp"

using namespace rlx;
using rlx::test::scenario_path;

namespace {

// A SAC policy after 300 steps: enough to be a non-trivial network, trained in ~0.3 s.
std::string trained_checkpoint(const test::TempDir& dir) {
  Scenario s = load_scenario(scenario_path("pendulum/gym_sac.yaml"),
                             {"train.steps=300", "train.eval.every=0", "train.eval.episodes=1",
                              "metrics.error=wrap(theta)"});
  TrainOptions opt;
  opt.out_dir = dir.str();
  const TrialOutcome t = train_trial(s, 0, opt);
  REQUIRE(t.status == "ok");
  return t.dir + "/checkpoint.safetensors";
}

}  // namespace

TEST_CASE("a checkpoint simulated greedily reproduces rlx eval's episode", "[unit][simulate]") {
  const test::TempDir dir("simulate_policy");
  const std::string ckpt = trained_checkpoint(dir);
  const Scenario s =
      load_scenario(scenario_path("pendulum/gym_sac.yaml"), {"metrics.error=wrap(theta)"});
  SimulateOptions opt;
  opt.policy = ckpt;
  opt.seed = 5;
  const SimulateResult sim = simulate(s, opt);
  CHECK(sim.failure.empty());
  CHECK(sim.steps == 200);

  EvalOptions eo;
  eo.episodes = 1;
  eo.seed = 5;  // eval resets its env from Rng(seed) exactly as simulate does
  const EvalOutcome ev = evaluate_checkpoint(ckpt, eo);
  CHECK(sim.total_reward == ev.mean_return);
  const CsvTable rows = parse_csv(ev.csv, "eval.csv");
  REQUIRE(rows.rows.size() == 1);
  const auto col = [&](const std::string& name) {
    const auto it = std::find(rows.header.begin(), rows.header.end(), name);
    REQUIRE(it != rows.header.end());
    return rows.rows[0][static_cast<std::size_t>(it - rows.header.begin())];
  };
  CHECK(std::stod(col("iae")) == sim.metrics.iae);
  CHECK(std::stod(col("effort")) == sim.metrics.effort);

  SECTION("greedy is deterministic, stochastic differs") {
    CHECK(simulate(s, opt).csv == sim.csv);
    opt.stochastic = true;
    const SimulateResult noisy = simulate(s, opt);
    CHECK(noisy.csv != sim.csv);
    CHECK(simulate(s, opt).csv == noisy.csv);  // seeded
  }
  SECTION("every policy starts from the same state") {
    SimulateOptions lqr = opt;
    lqr.policy = "lqr";
    const SimulateResult l = simulate(s, lqr);
    const CsvTable a = parse_csv(sim.csv, "a"), b = parse_csv(l.csv, "b");
    CHECK(a.rows[0][1] == b.rows[0][1]);  // theta at t0
    CHECK(a.rows[0][2] == b.rows[0][2]);  // omega at t0
  }
  SECTION("a checkpoint of another shape is refused") {
    const Scenario cartpole = load_scenario(scenario_path("cartpole/balance.yaml"));
    CHECK_THROWS_AS(simulate(cartpole, opt), ScenarioError);
  }
}

TEST_CASE("rlx simulate writes one trajectory per policy, metrics.csv and units.csv",
          "[unit][simulate][cli]") {
  const test::TempDir dir("simulate_cli");
  const auto out = dir / "sim";
  std::string log;
  const std::string base = "simulate " + scenario_path("cartpole/balance.yaml") +
                           " --set env.init.theta=0.1 --set env.error=theta --steps 300";
  REQUIRE(test::run_rlx(base + " --policy lqr --policy zero --out " + out.string(), log) == 0);
  CHECK_THAT(log, Catch::Contains("settling/s"));
  for (const char* f : {"lqr.csv", "zero.csv", "metrics.csv", "units.csv"})
    CHECK(std::filesystem::exists(out / f));
  const CsvTable m = read_csv_file((out / "metrics.csv").string());
  REQUIRE(m.rows.size() == 2);
  CHECK(m.rows[0][0] == "lqr");
  CHECK(m.header[5] == "settling_time");
  CHECK_FALSE(m.rows[0][5].empty());  // LQR settles from 0.1 rad
  CHECK(m.rows[1][5].empty());        // the unforced pendulum falls
  const CsvTable units = read_csv_file((out / "units.csv").string());
  CHECK(units.rows[3] == std::vector<std::string>{"theta", "rad"});

  SECTION("bad policies and labels: exit 2, nothing written") {
    const auto none = dir / "none";
    CHECK(test::run_rlx(base + " --policy lqrr --out " + none.string(), log) == 2);
    CHECK_THAT(log, Catch::Contains("did you mean 'lqr'"));
    CHECK(test::run_rlx(base + " --policy lqr --policy zero --label a --out " + none.string(),
                        log) == 2);
    CHECK(test::run_rlx(base + " --policy lqr --policy lqr --out " + none.string(), log) == 2);
    CHECK_THAT(log, Catch::Contains("--label"));
    CHECK(test::run_rlx(base + " --policy lqr --policy zero --out " + (dir / "x.csv").string(),
                        log) == 2);
    CHECK_FALSE(std::filesystem::exists(none));
    CHECK_FALSE(std::filesystem::exists(dir / "x.csv"));
  }
}
