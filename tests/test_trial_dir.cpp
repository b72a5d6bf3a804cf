// Issue 37, item 5: a trial directory stands for its checkpoint (rlx eval, rlx simulate
// --policy, rlx export); another directory is answered with the checkpoint it may mean.
// Before: "file is 0 bytes long" (eval) and "no such file" (simulate).
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using rlx::test::run_rlx;

namespace {

const std::string kSrc = RLX_SOURCE_DIR;
const std::string kQ = kSrc + "/scenarios/cartpole/gym_q_learning.yaml";
const std::string kPpo = kSrc + "/scenarios/pendulum/gym_ppo.yaml";

}  // namespace

TEST_CASE("a trial directory stands for its checkpoint; a run directory names one", "[unit][cli]") {
  const rlx::test::TempDir tmp("test_cli_trial_dir", rlx::test::memory_temp_root());
  const std::string run = tmp.str() + "/run";
  std::string out, by_file;
  REQUIRE(run_rlx("train " + kQ +
                      " --set train.steps=600 --set 'train.seeds=[0, 1]' "
                      "--set 'train.eval={every: 300, episodes: 2}' -q --out " +
                      run,
                  out) == 0);
  REQUIRE(run_rlx("eval " + run + "/seed0/checkpoint.safetensors --episodes 2", by_file) == 0);
  CHECK(run_rlx("eval " + run + "/seed0 --episodes 2", out) == 0);
  CHECK(out == by_file);
  CHECK(run_rlx("eval " + run + "/seed0/ --episodes 2", out) == 0);
  CHECK(out == by_file);
  // Issue 37, item 9: counts agree with their nouns.
  CHECK(run_rlx("eval " + run + "/seed0 --episodes 1", out) == 0);
  CHECK_THAT(out, Catch::Contains(" 1 episode, return"));

  CHECK(run_rlx("eval " + run + " --episodes 2", out) == 2);
  CHECK_THAT(out, Catch::Contains("'" + run +
                                  "' is a directory (2 checkpoints below it); did you "
                                  "mean " +
                                  run + "/seed0/checkpoint.safetensors?"));
  CHECK(run_rlx("eval " + tmp.str() + "/run/seed0/.. --episodes 2", out) == 2);
  fs::create_directories(tmp.str() + "/empty");
  CHECK(run_rlx("eval " + tmp.str() + "/empty", out) == 2);
  CHECK_THAT(out, Catch::Contains("holding no checkpoint.safetensors"));

  // simulate --policy: the label is the trial's name, as for the file.
  CHECK(run_rlx("simulate " + kQ + " --policy " + run + "/seed0 --policy " + run +
                    "/seed1/checkpoint.safetensors --steps 5",
                out) == 0);
  CHECK_THAT(out, Catch::Contains("\nseed0 ") && Catch::Contains("\nseed1 "));
  CHECK(run_rlx("simulate " + kQ + " --policy " + run + " --steps 5", out) == 2);
  CHECK_THAT(out, Catch::Contains("did you mean " + run + "/seed0/checkpoint.safetensors?"));
}

TEST_CASE("rlx export takes a trial directory", "[unit][cli][export]") {
  const rlx::test::TempDir tmp("test_cli_export_dir", rlx::test::memory_temp_root());
  const std::string run = tmp.str() + "/run";
  std::string out;
  REQUIRE(run_rlx("train " + kPpo + " --set train.steps=256 --set learner.n_steps=128 " +
                      "--set train.n_envs=1 " +
                      "--set 'train.seeds=[0]' --set 'train.eval={every: 256, episodes: 1}' -q "
                      "--out " +
                      run,
                  out) == 0);
  CHECK(run_rlx("export " + run + "/seed0 --out " + tmp.str() + "/deploy", out) == 0);
  // Issue 37, item 9: counts agree with their nouns.
  CHECK_THAT(out, Catch::Contains("3 observations -> 1 input,") && !Catch::Contains("1 inputs"));
  CHECK(fs::exists(tmp.str() + "/deploy/rlx_policy.c"));
}
