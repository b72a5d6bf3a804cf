// Control metrics as sweep metrics: a grid ranks its settings by mean settling time, and
// the value is the one `rlx eval` reports for the same checkpoint and episodes.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "results/eval/eval_run.hpp"
#include "results/table/csv.hpp"
#include "tests/cli_helpers.hpp"
#include "tests/learner_harness.hpp"

using namespace rlx;

TEST_CASE("a sweep metric mean_settling_time equals rlx eval's mean", "[unit][sweep][metrics]") {
  const test::TempDir dir("sweep_metrics");
  const auto grid = dir / "grid.yaml";
  std::ofstream(grid) << "name: settle-grid\n"
                      << "base: " << test::scenario_path("cartpole/gym_q_learning.yaml") << "\n"
                      << "set:\n  train.steps: 2000\n  train.eval: {every: 0, episodes: 2}\n"
                      << "  metrics.error: theta\n  metrics.band_kind: absolute\n"
                      << "  metrics.band: 0.05\n"
                      << "grid:\n  learner.learning_rate: [0.5, 0.1]\nseeds: 1\n"
                      << "metrics:\n  - name: settle\n    evaluate: {episodes: 3, seed: 4}\n"
                      << "    value: mean_settling_time\n"
                      << "  - name: effort\n    evaluate: {episodes: 3, seed: 4}\n"
                      << "    value: mean_effort\n";
  std::string log;
  const auto out = dir / "sweep";
  REQUIRE(test::run_rlx("sweep " + grid.string() + " --jobs 1 --out " + out.string(), log) == 0);
  const CsvTable r = read_csv_file((out / "results.csv").string());
  const auto col = [&](const std::string& name) {
    const auto it = std::find(r.header.begin(), r.header.end(), name);
    REQUIRE(it != r.header.end());
    return static_cast<std::size_t>(it - r.header.begin());
  };
  REQUIRE(r.rows.size() == 2);
  for (const auto& row : r.rows) {
    INFO(row[col("learner.learning_rate")]);
    REQUIRE_FALSE(row[col("settle")].empty());
    // The same evaluation by hand: rlx eval's mean over the same episodes.
    std::string trial;
    for (const auto& e : std::filesystem::directory_iterator(out / "trials"))
      if (e.path().filename().string().find("learning_rate=" + row[col("learner.learning_rate")]) !=
          std::string::npos)
        trial = e.path().string();
    REQUIRE_FALSE(trial.empty());
    EvalOptions eo;
    eo.episodes = 3;
    eo.seed = 4;
    const EvalOutcome ev = evaluate_checkpoint(trial + "/seed0/checkpoint.safetensors", eo);
    const auto& names = ControlMetrics::names();
    const auto at = [&](const std::string& n) {
      return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
    };
    CHECK(std::stod(row[col("settle")]) == Approx(ev.control.mean[at("settling_time")]));
    CHECK(std::stod(row[col("effort")]) == Approx(ev.control.mean[at("effort")]));
    CHECK(ev.control.mean[at("effort")] > 0.0);  // a bang-bang cart-pole pushes every step
  }
}
