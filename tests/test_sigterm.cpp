// SIGTERM (what Slurm sends at a job's time limit) stops `rlx train` and `rlx sweep` as
// Ctrl-C does: the running trials checkpoint, the command exits 143, and --resume ends with
// the same bytes as a run never stopped. Real signals to real processes.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using rlx::test::read_file;
using rlx::test::run_rlx;

namespace {

const std::string kBase = std::string(RLX_SOURCE_DIR) + "/scenarios/cartpole/gym_q_learning.yaml";
const std::string kGolden = std::string(RLX_SOURCE_DIR) + "/scenarios/ci/golden_grid.yaml";

// Waits (at most 60 s) until `path` exists.
void wait_for(const std::string& path) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(path) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

}  // namespace

TEST_CASE("SIGTERM checkpoints a training run and exits 143; --resume ends byte-identical",
          "[unit][cli][signal]") {
  const rlx::test::TempDir tmp("test_sigterm_train");
  const std::string ref = tmp.str() + "/ref", stopped = tmp.str() + "/stopped";
  const std::string set = " --set train.steps=400000 --set train.eval.every=100000";
  std::string out;
  REQUIRE(run_rlx("train " + kBase + set + " --out " + ref, out) == 0);

  const pid_t pid = rlx::test::spawn_rlx({"train", kBase, "--set", "train.steps=400000", "--set",
                                          "train.eval.every=100000", "--out", stopped});
  wait_for(stopped + "/seed0/run.log");  // training has started
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const int status = rlx::test::signal_and_wait(pid, SIGTERM);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 143);
  CHECK(fs::exists(stopped + "/seed0/checkpoint.safetensors"));
  CHECK_THAT(read_file(stopped + "/seed0/summary.json"), Catch::Contains("interrupted"));
  CHECK_THAT(read_file(stopped + "/seed0/run.log"), Catch::Contains("interrupted at step"));

  REQUIRE(run_rlx("train " + kBase + set + " --out " + stopped + " --resume", out) == 0);
  for (const char* f : {"episodes.csv", "evals.csv", "checkpoint.safetensors"})
    CHECK(read_file(stopped + "/seed0/" + f) == read_file(ref + "/seed0/" + f));
}

TEST_CASE("SIGTERM stops a sweep like Ctrl-C (exit 143); --resume completes it identically",
          "[unit][sweep][cli][signal]") {
  const rlx::test::TempDir tmp("test_sigterm_sweep");
  const std::string ref = tmp.str() + "/ref", stopped = tmp.str() + "/stopped";
  std::string out;
  REQUIRE(run_rlx("sweep " + kGolden + " --set train.steps=150000 --jobs 2 --out " + ref, out) ==
          0);
  const pid_t pid = rlx::test::spawn_rlx(
      {"sweep", kGolden, "--set", "train.steps=150000", "--jobs", "2", "--out", stopped});
  wait_for(stopped + "/sweep.json");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const int status = rlx::test::signal_and_wait(pid, SIGTERM);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 143);
  CHECK_FALSE(fs::exists(stopped + "/results.csv"));
  REQUIRE(run_rlx("sweep " + kGolden + " --set train.steps=150000 --out " + stopped + " --resume",
                  out) == 0);
  CHECK(read_file(stopped + "/results.csv") == read_file(ref + "/results.csv"));
  CHECK(read_file(stopped + "/table.csv") == read_file(ref + "/table.csv"));
}
