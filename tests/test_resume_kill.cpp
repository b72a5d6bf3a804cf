// Issue 16, "a killed sweep never resumes into wrong results": a run killed at any commit
// point (right after any rename of the atomic-file layer, through its RLX_TEST_ fault
// injection, core/io/fault_injection.hpp) and then continued with --resume ends with the
// bytes of a run never killed; no temporary survives; a full disk (ENOSPC) is a clean exit 2 that
// leaves the last checkpoint intact and is retried by --resume. Before the completion marker,
// the three kills of the issue resumed into a failed trial, a stale summary taken as final
// and a run reported finished at step 5500.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using rlx::test::read_file;
using rlx::test::run_rlx;

namespace {

const std::string kSrc = RLX_SOURCE_DIR;
const std::string kQ = kSrc + "/scenarios/cartpole/gym_q_learning.yaml";
const std::string kGolden = kSrc + "/scenarios/ci/golden_grid.yaml";

// A train run of three commits (checkpoints at 200 and 400, the end at 600).
const std::string kTinyTrain =
    " --set train.steps=600 --set train.checkpoint_every=200 --set 'train.seeds=[0]'"
    " --set 'train.eval={every: 300, episodes: 2}' -q";

struct Run {
  int code = 0;         // exit code, or 128 + signal
  bool killed = false;  // ended by SIGKILL
  std::string output;
};

// `rlx ARGS` with `env` ("NAME=value ...") in its environment.
Run run_env(const std::string& env, const std::string& args) {
  const std::string cmd = "env " + env + " " + RLX_BINARY + " " + args + " 2>&1";
  Run r;
  const int status = rlx::test::run_shell(cmd, r.output);
  if (WIFSIGNALED(status)) r.code = 128 + WTERMSIG(status);
  if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
  r.killed = r.code == 128 + 9;
  return r;
}

std::string kill_after(long n, const std::string& match = "") {
  std::string env = "RLX_TEST_KILL_AFTER_RENAME=" + std::to_string(n);
  if (!match.empty()) env += " RLX_TEST_KILL_RENAME_MATCH=" + match;
  return env;
}

std::vector<std::string> temporaries(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos)
      out.push_back(e.path().string());
  return out;
}

// summary.json without its wall-clock fields.
nlohmann::json summary_of(const std::string& path) {
  nlohmann::json j = nlohmann::json::parse(read_file(path));
  for (const char* k : {"wall_s", "steps_per_s", "time_split_s"}) j.erase(k);
  return j;
}

// A train run's deterministic files equal those of `ref`.
void check_train_equal(const std::string& dir, const std::string& ref) {
  for (const char* f : {"episodes.csv", "evals.csv", "updates.csv", "checkpoint.safetensors",
                        "complete.json", "config.yaml"}) {
    INFO(dir << "/seed0/" << f);
    CHECK(read_file(dir + "/seed0/" + f) == read_file(ref + "/seed0/" + f));
  }
  CHECK(summary_of(dir + "/seed0/summary.json") == summary_of(ref + "/seed0/summary.json"));
  CHECK(temporaries(dir).empty());
}

// A sweep's deterministic tables (and each trial's marker) equal those of `ref`.
void check_sweep_equal(const std::string& dir, const std::string& ref) {
  for (const char* f : {"results.csv", "table.csv", "table.md", "sweep.json"}) {
    INFO(dir << "/" << f);
    CHECK(read_file(dir + "/" + f) == read_file(ref + "/" + f));
  }
  for (const auto& e : fs::recursive_directory_iterator(ref))
    if (e.path().filename() == "complete.json" || e.path().filename() == "evals.csv") {
      const std::string mine = dir + "/" + fs::relative(e.path(), ref).string();
      INFO(mine);
      CHECK(read_file(mine) == read_file(e.path().string()));
    }
  CHECK(temporaries(dir).empty());
}

// A grid of two trials, each with two commits and an evaluated metric.
std::string tiny_grid(const std::string& dir) {
  const std::string path = dir + "/tiny_grid.yaml";
  std::ofstream(path) << "name: tiny\nbase: " << kQ
                      << "\nset:\n  train.steps: 600\n  train.checkpoint_every: 300\n"
                         "  train.eval: {every: 300, episodes: 2}\n"
                         "grid:\n  learner.learning_rate: [0.5, 0.1]\nseeds: 1\n"
                         "metrics:\n  - eval.mean_return\n  - train.episodes\n"
                         "  - name: tilt\n    evaluate: {episodes: 1}\n    value: mean_return\n";
  return path;
}

}  // namespace

TEST_CASE("rlx train killed after any commit point resumes byte-identical",
          "[unit][reliability][resume]") {
  const rlx::test::TempDir tmp("test_kill_train", rlx::test::memory_temp_root());
  const std::string ref = tmp.str() + "/ref";
  std::string out;
  REQUIRE(run_rlx("train " + kQ + kTinyTrain + " --out " + ref, out) == 0);
  long n = 1;
  for (; n < 100; ++n) {
    const std::string dir = tmp.str() + "/k" + std::to_string(n);
    const Run r = run_env(kill_after(n), "train " + kQ + kTinyTrain + " --out " + dir);
    if (!r.killed) {  // past the last commit point: the run finished untouched
      CHECK(r.code == 0);
      break;
    }
    INFO("killed after rename " << n);
    // A marker, once there, is the final one.
    const bool marked = fs::exists(dir + "/seed0/complete.json");
    CHECK((!marked ||
           read_file(dir + "/seed0/complete.json") == read_file(ref + "/seed0/complete.json")));
    REQUIRE(run_rlx("train " + kQ + kTinyTrain + " --out " + dir + " --resume", out) == 0);
    check_train_equal(dir, ref);
    fs::remove_all(dir);
  }
  // config.yaml, 3 commits of 6 files, the marker.
  CHECK(n == 21);
}

TEST_CASE("rlx sweep killed after any commit point resumes byte-identical",
          "[unit][reliability][resume][sweep]") {
  const rlx::test::TempDir tmp("test_kill_sweep", rlx::test::memory_temp_root());
  const std::string grid = tiny_grid(tmp.str());
  const std::string ref = tmp.str() + "/ref";
  std::string out;
  REQUIRE(run_rlx("sweep " + grid + " --jobs 1 -q --out " + ref, out) == 0);
  long n = 1;
  for (; n < 200; ++n) {
    const std::string dir = tmp.str() + "/k" + std::to_string(n);
    const Run r = run_env(kill_after(n), "sweep " + grid + " --jobs 1 -q --out " + dir);
    if (!r.killed) {
      CHECK(r.code == 0);
      break;
    }
    INFO("killed after rename " << n);
    REQUIRE(run_rlx("sweep " + grid + " --jobs 1 -q --resume --out " + dir, out) == 0);
    CHECK_THAT(out, Catch::Contains("0 failed"));
    check_sweep_equal(dir, ref);
    fs::remove_all(dir);
  }
  // sweep.json; per trial config.yaml, 2 commits of 6 files, the marker, result.json; the
  // four tables.
  CHECK(n == 1 + 2 * 15 + 4 + 1);
}

TEST_CASE("the three kills of issue 16 resume into the uninterrupted results",
          "[unit][reliability][resume][sweep]") {
  const rlx::test::TempDir tmp("test_kill_issue", rlx::test::memory_temp_root());
  const std::string& d = tmp.str();
  std::string out;
  SECTION("golden grid, --jobs 1, killed after the first checkpoint rename") {
    REQUIRE(run_rlx("sweep " + kGolden + " --jobs 1 -q --out " + d + "/ref", out) == 0);
    const Run r = run_env(kill_after(1, "checkpoint.safetensors"),
                          "sweep " + kGolden + " --jobs 1 -q --out " + d + "/k");
    REQUIRE(r.killed);
    CHECK(run_rlx("sweep " + kGolden + " --jobs 1 -q --resume --out " + d + "/k", out) == 0);
    CHECK_THAT(out, Catch::Contains("0 failed"));
    check_sweep_equal(d + "/k", d + "/ref");
    CHECK(run_rlx("diff " + kSrc + "/results/golden/golden_grid_table.csv " + d +
                      "/k/table.csv --key learner.learning_rate",
                  out) == 0);
  }
  SECTION("golden grid checkpointing every 4000 steps, killed after the second rename") {
    const std::string set = " --set train.checkpoint_every=4000";
    REQUIRE(run_rlx("sweep " + kGolden + set + " --jobs 1 -q --out " + d + "/ref", out) == 0);
    const Run r = run_env(kill_after(2, "checkpoint.safetensors"),
                          "sweep " + kGolden + set + " --jobs 1 -q --out " + d + "/k");
    REQUIRE(r.killed);
    CHECK(run_rlx("sweep " + kGolden + set + " --jobs 1 -q --resume --out " + d + "/k", out) == 0);
    CHECK_THAT(out, Catch::Contains("0 failed"));
    check_sweep_equal(d + "/k", d + "/ref");
  }
  SECTION("rlx train of 6000 steps checkpointing every 500, killed after the 12th rename") {
    const std::string set =
        " --set train.steps=6000 --set train.checkpoint_every=500 --set 'train.seeds=[0]' -q";
    REQUIRE(run_rlx("train " + kQ + set + " --out " + d + "/ref", out) == 0);
    const Run r = run_env(kill_after(12, "checkpoint.safetensors"),
                          "train " + kQ + set + " --out " + d + "/k");
    REQUIRE(r.killed);
    CHECK(run_rlx("train " + kQ + set + " --out " + d + "/k --resume", out) == 0);
    CHECK_THAT(out, Catch::Contains("seed 0: ok"));
    CHECK(summary_of(d + "/k/seed0/summary.json")["status"] == "ok");
    CHECK(summary_of(d + "/k/seed0/summary.json")["steps"] == 6000);
    check_train_equal(d + "/k", d + "/ref");
  }
}

TEST_CASE("--resume removes the temporaries a killed writer left", "[unit][reliability][resume]") {
  const rlx::test::TempDir tmp("test_kill_tmp", rlx::test::memory_temp_root());
  const std::string dir = tmp.str() + "/run";
  std::string out;
  const Run r = run_env(kill_after(4), "train " + kQ + kTinyTrain + " --out " + dir);
  REQUIRE(r.killed);
  // What a kill in the middle of a write leaves: the temporary of another (dead) process.
  std::ofstream(dir + "/seed0/checkpoint.safetensors.tmp.4000000") << "half a checkpoint";
  std::ofstream(dir + "/seed0/episodes.csv.tmp.77") << "episode,steps\n1,";
  REQUIRE(temporaries(dir).size() == 2);
  REQUIRE(run_rlx("train " + kQ + kTinyTrain + " --out " + dir + " --resume", out) == 0);
  CHECK(temporaries(dir).empty());
  CHECK(fs::exists(dir + "/seed0/complete.json"));

  // A sweep removes them in its own directory and in every trial's.
  const std::string grid = tiny_grid(tmp.str());
  const std::string sweep = tmp.str() + "/sweep";
  REQUIRE(run_env(kill_after(16), "sweep " + grid + " --jobs 1 -q --out " + sweep).killed);
  std::ofstream(sweep + "/results.csv.tmp.99") << "trial,";
  for (const auto& e : fs::directory_iterator(sweep + "/trials"))
    std::ofstream(e.path().string() + "/seed0/summary.json.tmp.123") << "{";
  REQUIRE(temporaries(sweep).size() >= 2);
  REQUIRE(run_rlx("sweep " + grid + " --jobs 1 -q --resume --out " + sweep, out) == 0);
  CHECK(temporaries(sweep).empty());
}

TEST_CASE("a full disk during train is exit 2, the last checkpoint intact; --resume finishes",
          "[unit][reliability][resume]") {
  const rlx::test::TempDir tmp("test_enospc_train", rlx::test::memory_temp_root());
  const std::string ref = tmp.str() + "/ref", dir = tmp.str() + "/full";
  std::string out;
  REQUIRE(run_rlx("train " + kQ + kTinyTrain + " --out " + ref, out) == 0);
  // The bytes of config.yaml and the first commit: the disk fills during the second.
  const std::string probe = tmp.str() + "/probe";
  REQUIRE(run_env(kill_after(7), "train " + kQ + kTinyTrain + " --out " + probe).killed);
  std::uintmax_t bytes = 0;
  for (const auto& e : fs::directory_iterator(probe + "/seed0"))
    if (e.path().filename() != "run.log") bytes += e.file_size();
  const Run r = run_env("RLX_TEST_ENOSPC_AFTER_BYTES=" + std::to_string(bytes + 100),
                        "train " + kQ + kTinyTrain + " --out " + dir);
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Catch::Contains("No space left on device") &&
                           Catch::Contains(dir + "/seed0/checkpoint.safetensors"));
  CHECK_THAT(r.output, !Catch::Contains("terminate"));
  CHECK(temporaries(dir).empty());
  CHECK_FALSE(fs::exists(dir + "/seed0/complete.json"));
  // The checkpoint of step 200 is whole: it evaluates.
  CHECK(read_file(dir + "/seed0/checkpoint.safetensors") ==
        read_file(probe + "/seed0/checkpoint.safetensors"));
  CHECK(run_rlx("eval " + dir + "/seed0/checkpoint.safetensors --episodes 1", out) == 0);
  CHECK_THAT(out, Catch::Contains("after 200 steps"));
  REQUIRE(run_rlx("train " + kQ + kTinyTrain + " --out " + dir + " --resume", out) == 0);
  check_train_equal(dir, ref);
}

TEST_CASE("a trial the full disk stopped is run again by --resume; a diverged one stays failed",
          "[unit][reliability][resume][sweep]") {
  const rlx::test::TempDir tmp("test_enospc_sweep", rlx::test::memory_temp_root());
  const std::string grid = tiny_grid(tmp.str());
  const std::string ref = tmp.str() + "/ref", dir = tmp.str() + "/full";
  std::string out;
  REQUIRE(run_rlx("sweep " + grid + " --jobs 1 -q --out " + ref, out) == 0);
  // The disk fills in the middle of the sweep (past sweep.json and the first trial's files).
  std::uintmax_t bytes = fs::file_size(ref + "/sweep.json");
  for (const auto& e : fs::recursive_directory_iterator(ref + "/trials"))
    if (e.path().string().find("s000") != std::string::npos && e.is_regular_file() &&
        e.path().filename() != "run.log")
      bytes += e.file_size();
  const Run r = run_env("RLX_TEST_ENOSPC_AFTER_BYTES=" + std::to_string(bytes + 3000),
                        "sweep " + grid + " --jobs 1 -q --out " + dir);
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Catch::Contains("No space left on device"));
  CHECK(temporaries(dir).empty());
  CHECK(fs::exists(dir + "/sweep.json"));
  CHECK_FALSE(fs::exists(dir + "/results.csv"));
  REQUIRE(run_rlx("sweep " + grid + " --jobs 1 -q --resume --out " + dir, out) == 0);
  CHECK_THAT(out, Catch::Contains("0 failed"));
  check_sweep_equal(dir, ref);

  // result.json files as an earlier rlx wrote them: a disk-full failure is run again, a
  // divergence is kept.
  std::vector<std::string> results;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename() == "result.json") results.push_back(e.path().string());
  REQUIRE(results.size() == 2);
  std::sort(results.begin(), results.end());
  auto set_status = [](const std::string& path, const std::string& status) {
    nlohmann::json j = nlohmann::json::parse(read_file(path));
    j["status"] = status;
    std::ofstream(path) << j.dump(2) << "\n";
  };
  set_status(results[0], "failed: cannot write 'x/summary.json': write: No space left on device");
  set_status(results[1], "failed: learner diverged (non-finite Q value) at step 312");
  fs::remove(dir + "/results.csv");
  CHECK(run_rlx("sweep " + grid + " --jobs 1 --resume --out " + dir, out) == 1);
  CHECK_THAT(out, Catch::Contains("1 run now") && Catch::Contains("1 failed"));
  CHECK(nlohmann::json::parse(read_file(results[0]))["status"] == "ok");
  CHECK_THAT(read_file(dir + "/results.csv"), Catch::Contains("learner diverged"));
}

TEST_CASE("random SIGKILL, SIGTERM and SIGINT at 20 points; --resume ends byte-identical",
          "[slow][reliability][resume][sweep]") {
  const rlx::test::TempDir tmp("test_kill_random", rlx::test::memory_temp_root());
  const std::string grid = tiny_grid(tmp.str());
  const std::string ref = tmp.str() + "/ref", tref = tmp.str() + "/tref";
  std::string out;
  REQUIRE(run_rlx("sweep " + grid + " --jobs 2 -q --out " + ref, out) == 0);
  REQUIRE(run_rlx("train " + kQ + kTinyTrain + " --out " + tref, out) == 0);
  std::mt19937 rng(16);
  const int signals[] = {9, 15, 2};
  for (int k = 0; k < 20; ++k) {
    const bool sweep = k % 2 == 0;
    const int sig = signals[rng() % 3];
    const long n = 1 + static_cast<long>(rng() % (sweep ? 31 : 17));
    const std::string dir = tmp.str() + "/r" + std::to_string(k);
    const std::string env = kill_after(n) + " RLX_TEST_KILL_SIGNAL=" + std::to_string(sig);
    INFO("point " << k << ": signal " << sig << " after rename " << n);
    const std::string args = sweep ? "sweep " + grid + " --jobs 2 -q --out " + dir
                                   : "train " + kQ + kTinyTrain + " --out " + dir;
    const Run r = run_env(env, args);
    CHECK((r.code == 128 + sig || r.code == 0));  // a stop at the very end finishes
    REQUIRE(run_rlx(args + " --resume", out) == 0);
    if (sweep)
      check_sweep_equal(dir, ref);
    else
      check_train_equal(dir, tref);
  }
}

TEST_CASE("train.keep_best: a kill after a best agent was saved resumes into the same files",
          "[unit][reliability][resume][keep_best]") {
  const rlx::test::TempDir tmp("test_kill_best", rlx::test::memory_temp_root());
  const std::string set =
      " --set train.steps=3000 --set train.checkpoint_every=1000"
      " --set 'train.seeds=[0]' --set 'train.eval={every: 250, episodes: 2}'"
      " --set train.keep_best=true -q";
  std::string out;
  const std::string ref = tmp.str() + "/ref";
  REQUIRE(run_rlx("train " + kQ + set + " --out " + ref, out) == 0);
  for (const long n : {1L, 2L, 3L}) {
    const std::string dir = tmp.str() + "/k" + std::to_string(n);
    const Run r = run_env(kill_after(n, "checkpoint_best.safetensors"),
                          "train " + kQ + set + " --out " + dir);
    if (!r.killed) break;  // fewer new bests than n
    INFO("killed after saving best agent " << n);
    REQUIRE(run_rlx("train " + kQ + set + " --out " + dir + " --resume", out) == 0);
    check_train_equal(dir, ref);
    CHECK(read_file(dir + "/seed0/checkpoint_best.safetensors") ==
          read_file(ref + "/seed0/checkpoint_best.safetensors"));
  }
}
