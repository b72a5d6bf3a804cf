// rlx sweep and rlx merge: grid files, determinism across --jobs and shards, resume after a
// real kill, refusal of an edited grid, failed trials, and CI's golden table.
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "results/table/diff.hpp"
#include "scenarios/grid.hpp"
#include "tests/cli_helpers.hpp"

using namespace rlx;
using rlx::test::read_file;
using rlx::test::run_rlx;
namespace fs = std::filesystem;

namespace {

const std::string kBase = std::string(RLX_SOURCE_DIR) + "/scenarios/cartpole/gym_q_learning.yaml";
const std::string kGolden = std::string(RLX_SOURCE_DIR) + "/scenarios/ci/golden_grid.yaml";

std::string write_grid(const std::string& dir, const std::string& body) {
  const std::string path = dir + "/grid.yaml";
  std::ofstream(path) << "name: test-grid\nbase: " << kBase << "\n" << body;
  return path;
}

std::string load_error(const std::string& path) {
  try {
    load_grid(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

int count_results(const std::string& dir) {
  int n = 0;
  if (!fs::exists(dir + "/trials")) return 0;
  for (const auto& e : fs::recursive_directory_iterator(dir + "/trials"))
    n += e.path().filename() == "result.json";
  return n;
}

// Starts `rlx sweep` of the golden grid with longer trials into `out`, waits until `trials`
// of them have a result, then sends `signal`; returns the wait status.
int interrupt_sweep(const std::string& out, const std::string& jobs, int trials, int signal) {
  const pid_t pid = rlx::test::spawn_rlx(
      {"sweep", kGolden, "--set", "train.steps=150000", "--jobs", jobs, "--out", out});
  const auto t0 = std::chrono::steady_clock::now();
  while (count_results(out) < trials &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return rlx::test::signal_and_wait(pid, signal);
}

}  // namespace

TEST_CASE("a grid is the cartesian product of its keys times zip groups", "[unit][sweep]") {
  const test::TempDir tmp("test_sweep_product");
  const std::string& dir = tmp.str();
  const Grid g = load_grid(write_grid(dir,
                                      "set: {train.steps: 1000}\n"
                                      "grid:\n"
                                      "  learner.learning_rate: [0.5, 0.1, 0.05]\n"
                                      "  learner.gamma: [0.99, 0.9]\n"
                                      "zip:\n"
                                      "  - learner.exploration_decay: [0.97, 0.9]\n"
                                      "    learner.exploration_final_eps: [0, 0.05]\n"
                                      "seeds: [3, 7]\n"
                                      "metrics: [eval.mean_return, train.wall_s]\n"));
  REQUIRE(g.keys == std::vector<std::string>{"learner.learning_rate", "learner.gamma",
                                             "learner.exploration_decay",
                                             "learner.exploration_final_eps"});
  REQUIRE(g.settings.size() == 12);
  CHECK(g.seeds == std::vector<std::uint64_t>{3, 7});
  CHECK(g.trial_count() == 24);
  // The first key varies slowest; the zip keys move together.
  CHECK(g.settings[0].values == std::vector<std::string>{"0.5", "0.99", "0.97", "0"});
  CHECK(g.settings[1].values == std::vector<std::string>{"0.5", "0.99", "0.9", "0.05"});
  CHECK(g.settings[2].values == std::vector<std::string>{"0.5", "0.9", "0.97", "0"});
  CHECK(g.settings[11].values == std::vector<std::string>{"0.05", "0.9", "0.9", "0.05"});
  CHECK(g.settings[11].scenario.learner.values.size() > 0);
  CHECK(g.settings[5].scenario.train.steps == 1000);
  CHECK_FALSE(g.metrics[0].is_time());
  CHECK(g.metrics[1].is_time());
  CHECK(g.hash.size() == 16);
  // seeds: N means 0..N-1.
  const Grid h = load_grid(write_grid(dir, "seeds: 3\nmetrics: eval.mean_return\n"));
  CHECK(h.settings.size() == 1);
  CHECK(h.seeds == std::vector<std::uint64_t>{0, 1, 2});
}

TEST_CASE("grid errors name the file, line, key and the nearest valid choice", "[unit][sweep]") {
  const test::TempDir tmp("test_sweep_errors");
  const std::string& dir = tmp.str();
  struct BadGrid {
    const char* body;
    std::vector<const char*> says;  // each must be in the message
  };
  const std::vector<BadGrid> cases = {
      {"seeds: 2\nmetrics: [eval.mean_retrun]\n", {"grid.yaml:4:", "eval.mean_return"}},
      {"grid: {learner.learning_rate: [0.5]}\nseeds: 2\nmetric: [eval.mean_return]\n",
       {"unknown key 'metric'", "metrics"}},
      {"zip:\n  - {learner.gamma: [0.9, 0.99], learner.learning_rate: [0.5]}\nseeds: 1\n"
       "metrics: eval.mean_return\n",
       {"has 1 values but 'learner.gamma' has 2"}},
      // A varied key the scenario does not know is reported at the grid's line, with the
      // scenario loader's suggestion.
      {"grid:\n  learner.learnin_rate: [0.5, 0.1]\nseeds: 1\nmetrics: eval.mean_return\n",
       {"grid.yaml:4:3:", "learning_rate"}},
      // Issue 37: at the key, not at a table baseline that names the key correctly (which
      // was "not a varied key (did you mean 'learner.learnin_rate'?)").
      {"grid:\n  learner.learnin_rate: [0.5, 0.1]\nseeds: 1\nmetrics: eval.mean_return\n"
       "table: {baseline: {learner.learning_rate: 0.5}}\n",
       {"grid.yaml:4:3:", "unknown q_learning hyperparameter 'learnin_rate'",
        "did you mean 'learning_rate'"}},
      // A bad value is still reported at the value.
      {"grid:\n  learner.learning_rate: [0.5, -1]\nseeds: 1\nmetrics: eval.mean_return\n",
       {"grid.yaml:4:32:", "out of range"}},
      {"grid: {learner.gamma: [0.9]}\nseeds: 1\nmetrics: eval.mean_return\n"
       "table: {baseline: {learner.gamma: 0.5}}\n",
       {"baseline learner.gamma = 0.5 is not a setting"}},
      {"grid: {learner.gamma: [0.9]}\nseeds: [1, 1]\nmetrics: eval.mean_return\n",
       {"seed 1 is listed twice"}},
      {"seeds: 1\nmetrics:\n  - {name: m, value: mean_retrn}\n", {"mean_return"}},
      {"seeds: 1\nmetrics:\n  - {name: m, value: mean_return, evaluate: {set: "
       "{env.init.thetta: 0}}}\n",
       {"evaluate.set", "theta"}},
      {"grid: {learner.gamma: [0.9]}\nseeds: 1\nmetrics:\n  - {name: seed, value: "
       "mean_return}\n",
       {"also a column of results.csv"}},
  };
  for (const BadGrid& c : cases) {
    INFO(c.body);
    const std::string e = load_error(write_grid(dir, c.body));
    for (const char* part : c.says) CHECK_THAT(e, Catch::Contains(part));
  }
  const std::string missing = dir + "/missing_base.yaml";
  std::ofstream(missing) << "base: nowhere.yaml\nseeds: 1\nmetrics: eval.mean_return\n";
  CHECK_THAT(load_error(missing), Catch::Contains("no such file"));
}

TEST_CASE("bad grids exit 2 and write nothing", "[unit][sweep][cli]") {
  const test::TempDir tmp("test_sweep_bad_cli");
  const std::string& dir = tmp.str();
  const std::string grid = write_grid(dir,
                                      "grid: {learner.bins: [[1, 1, 6, 12], [0, 1, 6, 12]]}\n"
                                      "seeds: 1\nmetrics: eval.mean_return\n");
  std::string out;
  CHECK(run_rlx("sweep " + grid + " --out " + dir + "/out", out) == 2);
  CHECK_FALSE(fs::exists(dir + "/out"));
  CHECK(run_rlx("validate " + grid, out) == 2);
  CHECK(run_rlx("sweep " + kGolden + " --shard 3/2 --out " + dir + "/out", out) == 2);
  CHECK_THAT(out, Catch::Contains("1 <= K <= N"));
  CHECK(run_rlx("validate " + kGolden, out) == 0);
  CHECK_THAT(out, Catch::Contains("6 trials"));
}

TEST_CASE("results.csv is byte-identical for --jobs 1 and --jobs 2", "[unit][sweep][cli]") {
  const test::TempDir tmp("test_sweep_jobs");
  const std::string& dir = tmp.str();
  std::string out;
  REQUIRE(run_rlx("sweep " + kGolden + " --jobs 1 --out " + dir + "/j1", out) == 0);
  REQUIRE(run_rlx("sweep " + kGolden + " --jobs 2 --out " + dir + "/j2", out) == 0);
  const std::string a = read_file(dir + "/j1/results.csv");
  CHECK(a.size() > 100);
  CHECK(a == read_file(dir + "/j2/results.csv"));
  CHECK(read_file(dir + "/j1/table.csv") == read_file(dir + "/j2/table.csv"));
  CHECK(read_file(dir + "/j1/table.md") == read_file(dir + "/j2/table.md"));
  // One row per trial, each trial in its own directory as rlx train writes it.
  CHECK(parse_csv(a, "results.csv").rows.size() == 6);
  CHECK(fs::exists(dir + "/j1/trials/s001_learning_rate=0.1/seed2/checkpoint.safetensors"));
  CHECK(fs::exists(dir + "/j1/trials/s001_learning_rate=0.1/seed2/episodes.csv"));
  // A second run into the same directory without --resume is refused.
  CHECK(run_rlx("sweep " + kGolden + " --out " + dir + "/j1", out) == 2);
  CHECK_THAT(out, Catch::Contains("--resume"));
}

TEST_CASE("merged shards equal a single-machine run byte for byte", "[unit][sweep][cli]") {
  const test::TempDir tmp("test_sweep_shards");
  const std::string& dir = tmp.str();
  std::string out;
  REQUIRE(run_rlx("sweep " + kGolden + " --out " + dir + "/all", out) == 0);
  REQUIRE(run_rlx("sweep " + kGolden + " --shard 1/2 --out " + dir + "/s1", out) == 0);
  // Slurm's job-array variables select the shard when --shard is absent.
  const std::string env = "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2 SLURM_ARRAY_TASK_MIN=0 ";
  const std::string cmd =
      env + RLX_BINARY + " sweep " + kGolden + " --out " + dir + "/s2 >/dev/null 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  CHECK(parse_csv(read_file(dir + "/s1/results.csv"), "s1").rows.size() == 3);
  CHECK(parse_csv(read_file(dir + "/s2/results.csv"), "s2").rows.size() == 3);
  REQUIRE(run_rlx("merge " + dir + "/s2 " + dir + "/s1 --out " + dir + "/merged", out) == 0);
  for (const char* f : {"results.csv", "table.csv", "table.md", "sweep.json"})
    CHECK(read_file(dir + "/merged/" + f) == read_file(dir + "/all/" + f));
  // An incomplete or overlapping set of shards is refused.
  CHECK(run_rlx("merge " + dir + "/s1 --out " + dir + "/m2", out) == 2);
  CHECK_THAT(out, Catch::Contains("in none of the inputs"));
  CHECK(run_rlx("merge " + dir + "/s1 " + dir + "/all --out " + dir + "/m2", out) == 2);
  CHECK_FALSE(fs::exists(dir + "/m2"));
}

TEST_CASE("--resume after a real kill runs only what is missing, with the same results",
          "[unit][sweep][cli]") {
  const test::TempDir tmp("test_sweep_kill");
  const std::string& dir = tmp.str();
  // Longer trials than the golden grid's so that the kill lands mid-sweep.
  const std::string set = " --set train.steps=150000 --jobs 1";
  std::string out;
  REQUIRE(run_rlx("sweep " + kGolden + set + " --out " + dir + "/ref", out) == 0);

  const std::string killed = dir + "/killed";
  const int status = interrupt_sweep(killed, "1", 2, SIGKILL);
  REQUIRE(WIFSIGNALED(status));
  const int finished = count_results(killed);
  INFO("trials finished before the kill: " << finished);
  REQUIRE(finished >= 2);
  REQUIRE(finished < 6);
  CHECK_FALSE(fs::exists(killed + "/results.csv"));

  REQUIRE(run_rlx("sweep " + kGolden + set + " --out " + killed + " --resume", out) == 0);
  CHECK_THAT(out, Catch::Contains(std::to_string(finished) + " already done"));
  CHECK(read_file(killed + "/results.csv") == read_file(dir + "/ref/results.csv"));
  CHECK(read_file(killed + "/table.csv") == read_file(dir + "/ref/table.csv"));

  // An edited grid (here: another --set value) is refused for resume.
  CHECK(run_rlx("sweep " + kGolden + " --set train.steps=1000 --out " + killed + " --resume",
                out) == 2);
  CHECK_THAT(out, Catch::Contains("the grid changed since this sweep started"));
  // ... naming the key that changed, read from the trials' config.yaml.
  CHECK_THAT(out, Catch::Contains("train.steps is 150000 in the sweep's trials, 1000 now"));
  CHECK(run_rlx("sweep " + kGolden + set + " --set learner.gamma=0.9 --out " + killed + " --resume",
                out) == 2);
  CHECK_THAT(out, Catch::Contains("learner.gamma is 0.999 in the sweep's trials, 0.9 now"));
}

TEST_CASE("Ctrl-C checkpoints the running trials and exits 130; --resume completes the sweep",
          "[unit][sweep][cli]") {
  const test::TempDir tmp("test_sweep_sigint");
  const std::string& dir = tmp.str();
  std::string out;
  REQUIRE(run_rlx("sweep " + kGolden + " --set train.steps=150000 --out " + dir + "/ref", out) ==
          0);
  const std::string stopped = dir + "/stopped";
  const int status = interrupt_sweep(stopped, "2", 1, SIGINT);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  CHECK_FALSE(fs::exists(stopped + "/results.csv"));
  REQUIRE(run_rlx("sweep " + kGolden + " --set train.steps=150000 --out " + stopped + " --resume",
                  out) == 0);
  CHECK(read_file(stopped + "/results.csv") == read_file(dir + "/ref/results.csv"));
}

TEST_CASE("a diverging trial is recorded as failed and the sweep goes on", "[unit][sweep][cli]") {
  const test::TempDir tmp("test_sweep_failed");
  const std::string& dir = tmp.str();
  const std::string grid = write_grid(dir,
                                      "set: {train.steps: 2000}\n"
                                      "grid:\n"
                                      "  reward.formula: ['1', 'log(abs(x) - abs(x))']\n"
                                      "seeds: 2\n"
                                      "metrics: [eval.mean_return]\n");
  std::string out;
  CHECK(run_rlx("sweep " + grid + " --out " + dir + "/out", out) == 1);
  const CsvTable t = read_csv_file(dir + "/out/results.csv");
  REQUIRE(t.rows.size() == 4);
  CHECK(t.rows[0].back() == "ok");
  CHECK(t.rows[1].back() == "ok");
  CHECK_THAT(t.rows[2].back(), Catch::StartsWith("failed: the reward is not finite"));
  CHECK(t.rows[2][3].empty());
  const CsvTable table = read_csv_file(dir + "/out/table.csv");
  REQUIRE(table.rows.size() == 2);
  CHECK(table.rows[1][2] == "2");  // failed
}

TEST_CASE("train.episodes budgets episodes; steps stay a cap", "[unit][sweep]") {
  const test::TempDir tmp("test_sweep_episodes");
  const std::string& dir = tmp.str();
  std::string out;
  REQUIRE(
      run_rlx("train " + kBase + " --set train.episodes=7 --set train.steps=100000 --out " + dir,
              out) == 0);
  const CsvTable eps = read_csv_file(dir + "/seed0/episodes.csv");
  CHECK(eps.rows.size() == 7);
  // Q-learning from scratch falls within 500 steps, so the episode budget ended the run.
  CHECK(std::stol(eps.rows.back()[1]) < 7 * 500);
  REQUIRE(run_rlx("train " + kBase + " --set train.episodes=50 --set train.steps=300 --out " + dir +
                      "/cap",
                  out) == 0);
  CHECK(std::stol(read_csv_file(dir + "/cap/seed0/episodes.csv").rows.back()[1]) <= 300);
}

TEST_CASE("update.<field> reports the learner's last update metric; one it lacks is empty",
          "[unit][sweep][cli]") {
  const test::TempDir tmp("test_sweep_update_metric");
  const std::string& dir = tmp.str();
  const std::string grid = write_grid(dir,
                                      "set: {train.steps: 2000}\nseeds: 1\n"
                                      "metrics: [update.epsilon, update.val_loss]\n");
  std::string out;
  REQUIRE(run_rlx("sweep " + grid + " --out " + dir + "/out", out) == 0);
  const CsvTable r = read_csv_file(dir + "/out/results.csv");
  REQUIRE(r.rows.size() == 1);
  // The trial's summary.json holds the same epsilon (q_learning reports epsilon, not val_loss).
  const auto summary =
      nlohmann::json::parse(read_file(dir + "/out/trials/s000/seed0/summary.json"));
  const double eps = summary.at("last_update").at("epsilon").get<double>();
  CHECK(eps > 0.0);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(r.header.begin(), r.header.end(), name);
    REQUIRE(it != r.header.end());
    return static_cast<std::size_t>(it - r.header.begin());
  };
  CHECK(std::stod(r.rows[0][column("update.epsilon")]) == Approx(eps).epsilon(1e-9));
  CHECK(r.rows[0][column("update.val_loss")].empty());
  // update. needs a field name.
  CHECK_THAT(load_error(write_grid(dir, "seeds: 1\nmetrics: [update.]\n")),
             Catch::Contains("update.<learner metric>"));
}

TEST_CASE("the golden grid's table matches results/golden", "[unit][sweep][golden]") {
  const test::TempDir tmp("test_sweep_golden");
  const std::string& dir = tmp.str();
  std::string out;
  REQUIRE(run_rlx("sweep " + kGolden + " --out " + dir + "/out", out) == 0);
  // rlx diff is what CI uses; tolerances absorb last-bit differences between CPUs.
  const std::string golden = std::string(RLX_SOURCE_DIR) + "/results/golden/golden_grid_table.csv";
  const int rc = run_rlx(
      "diff " + golden + " " + dir + "/out/table.csv --rtol 1e-9 --key " + "learner.learning_rate",
      out);
  INFO(out);
  CHECK(rc == 0);
}

TEST_CASE("the cart-pole golden grid's table matches results/golden", "[unit][sweep][golden]") {
  // scenarios/ci/golden_cartpole.yaml, derived from 001 Fig. 3.4 (scenarios/cartpole): PPO
  // and A2C networks on the DP45 cart-pole, train.stop_when, table.best, mean_sq_final_error.
  const test::TempDir tmp("test_sweep_golden_cartpole");
  const std::string& dir = tmp.str();
  std::string out;
  REQUIRE(run_rlx("sweep " + std::string(RLX_SOURCE_DIR) + "/scenarios/ci/golden_cartpole.yaml" +
                      " --jobs 2 --out " + dir + "/out",
                  out) == 0);
  const std::string golden =
      std::string(RLX_SOURCE_DIR) + "/results/golden/golden_cartpole_table.csv";
#if defined(__clang__) || defined(__SANITIZE_ADDRESS__)
  // The table holds float-network results in the arithmetic of the GCC release build
  // (scripts/build.sh) that made it. clang contracts and schedules float arithmetic
  // differently, and so does GCC once ASan's instrumentation changes what it optimises (the
  // sanitized GCC build differs from the 6th significant digit): those builds check the
  // table's layout, not its numbers.
  auto first_line = [](const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    return line;
  };
  CHECK(first_line(dir + "/out/table.csv") == first_line(golden));
#else
  const int rc =
      run_rlx("diff " + golden + " " + dir + "/out/table.csv --rtol 1e-9 --key learner.type", out);
  INFO(out);
  CHECK(rc == 0);
#endif
}
