// `--env-threads`: the worker pool runs every item once, reports the failure a serial loop
// would meet first, and a trial whose n_envs envs step on several threads writes the same
// bytes as one stepping them in turn (MuJoCo crane and an ODE plant, with episode resets).
#include <atomic>
#include <catch2/catch.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/learn/worker_pool.hpp"
#include "results/train/train_run.hpp"
#include "scenarios/scenario.hpp"
#include "tests/cli_helpers.hpp"
#include "tests/learner_harness.hpp"

using namespace rlx;
using rlx::test::read_file;
using rlx::test::scenario_path;

TEST_CASE("WorkerPool runs each item once, on any thread count, again and again", "[threads]") {
  for (const int threads : {1, 2, 3, 5})
    for (const int n : {1, 2, 3, 7, 64}) {
      WorkerPool pool(threads);
      std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
      for (int round = 0; round < 50; ++round)
        pool.run(n, [&](int i) { hits[static_cast<std::size_t>(i)].fetch_add(1); });
      int wrong = 0;
      for (const auto& h : hits) wrong += h.load() != 50;
      INFO("threads " << threads << " n " << n);
      CHECK(wrong == 0);
    }
  CHECK_THROWS_AS(WorkerPool(0), std::invalid_argument);
}

TEST_CASE("WorkerPool rethrows the lowest failing item after every item ran", "[threads]") {
  WorkerPool pool(3);
  std::vector<std::atomic<int>> ran(6);
  try {
    pool.run(6, [&](int i) {
      ran[static_cast<std::size_t>(i)] = 1;
      if (i == 2 || i == 4) throw std::runtime_error("item " + std::to_string(i));
    });
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()) == "item 2");
  }
  for (const auto& r : ran) CHECK(r.load() == 1);
  // and it is usable afterwards
  std::atomic<int> sum{0};
  pool.run(4, [&](int i) { sum += i; });
  CHECK(sum.load() == 6);
}

namespace {

TrialOutcome train_with(const test::TempDir& dir, const std::string& scenario,
                        const std::vector<std::string>& sets, int threads) {
  TrainOptions opt;
  opt.out_dir = dir.str();
  opt.env_threads = threads;
  return train_trial(load_scenario(scenario_path(scenario), sets), 0, opt);
}

// The files of one trial trained with `threads` env threads.
std::vector<std::string> trial_files(const std::string& scenario,
                                     const std::vector<std::string>& sets, int threads) {
  const test::TempDir dir("env_threads");
  const TrialOutcome t = train_with(dir, scenario, sets, threads);
  REQUIRE(t.status == "ok");
  return {read_file(t.dir + "/checkpoint.safetensors"), read_file(t.dir + "/episodes.csv"),
          read_file(t.dir + "/evals.csv")};
}

}  // namespace

TEST_CASE("a trial's envs stepped on several threads give the serial trial's bytes", "[threads]") {
  SECTION("ODE plant, PPO, 4 envs, episodes reset mid-run") {
    const std::vector<std::string> sets = {"train.steps=1600",     "train.n_envs=4",
                                           "learner.n_steps=64",   "learner.batch_size=64",
                                           "train.eval.every=800", "train.eval.episodes=1"};
    const auto serial = trial_files("pendulum/gym_ppo.yaml", sets, 1);
    CHECK(trial_files("pendulum/gym_ppo.yaml", sets, 4) == serial);
    CHECK(trial_files("pendulum/gym_ppo.yaml", sets, 3) == serial);  // uneven split
  }
  SECTION("MuJoCo crane, PPO, 3 envs") {
    const std::vector<std::string> sets = {"train.steps=96",     "train.n_envs=3",
                                           "learner.n_steps=16", "learner.batch_size=16",
                                           "train.eval.every=0", "train.eval.episodes=1",
                                           "env.max_steps=20"};
    const auto serial = trial_files("crane/policy_a.yaml", sets, 1);
    CHECK(trial_files("crane/policy_a.yaml", sets, 3) == serial);
  }
}

TEST_CASE("a trial whose env fails on a worker thread fails as the serial trial does",
          "[threads]") {
  // -inf once |omega| > 2: the envs reach it at different steps
  const std::vector<std::string> sets = {
      "train.steps=4000", "train.n_envs=3", "learner.n_steps=64", "learner.batch_size=64",
      "reward={term: expr, formula: 'abs(omega) > 2 ? log(abs(omega) - abs(omega)) : -1'}"};
  const test::TempDir a("env_threads_fail1"), b("env_threads_fail3");
  const TrialOutcome serial = train_with(a, "pendulum/gym_ppo.yaml", sets, 1);
  const TrialOutcome threaded = train_with(b, "pendulum/gym_ppo.yaml", sets, 3);
  CHECK_THAT(serial.status, Catch::StartsWith("failed: the reward is not finite"));
  CHECK(threaded.status == serial.status);
  CHECK(threaded.steps == serial.steps);
}
