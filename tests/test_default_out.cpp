// Issue 37, item 7: without --out, `rlx train` writes runs/<scenario name>, numbered when it
// is taken (RL Zoo's logs/<algo>/<env>_<n>), says where, and --resume continues the last.
// Before, every scenario went to runs/seed<k>: a second scenario was "already holds a run".
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSrc = RLX_SOURCE_DIR;
const std::string kShort =
    " --set train.steps=300 --set 'train.seeds=[0]' --set 'train.eval={every: 300, episodes: 1}'";

// `rlx ARGS` run in `dir`; the exit code, stdout+stderr in `out`.
int rlx_in(const std::string& dir, const std::string& args, std::string& out) {
  const int status =
      rlx::test::run_shell("cd '" + dir + "' && " + RLX_BINARY + " " + args + " 2>&1", out);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("rlx train without --out writes runs/<scenario name>, numbered when taken",
          "[unit][cli]") {
  const rlx::test::TempDir tmp("test_default_out", rlx::test::memory_temp_root());
  const std::string q = "train " + kSrc + "/scenarios/cartpole/gym_q_learning.yaml" + kShort;
  const std::string dqn = "train " + kSrc + "/scenarios/cartpole/gym_dqn.yaml" + kShort;
  std::string out;
  REQUIRE(rlx_in(tmp.str(), q, out) == 0);
  CHECK_THAT(out, Catch::Contains("writing runs/cartpole-gym-q-learning/") &&
                      Catch::Contains("-> runs/cartpole-gym-q-learning/seed0"));
  CHECK(fs::exists(tmp / "runs/cartpole-gym-q-learning/seed0/checkpoint.safetensors"));
  // A second scenario does not collide with the first.
  REQUIRE(rlx_in(tmp.str(), dqn, out) == 0);
  CHECK(fs::exists(tmp / "runs/cartpole-gym-dqn/seed0/checkpoint.safetensors"));
  // The same scenario again: the next number.
  REQUIRE(rlx_in(tmp.str(), q, out) == 0);
  CHECK_THAT(out, Catch::Contains("-> runs/cartpole-gym-q-learning_2/seed0"));
  REQUIRE(rlx_in(tmp.str(), q, out) == 0);
  CHECK_THAT(out, Catch::Contains("-> runs/cartpole-gym-q-learning_3/seed0"));
  // --resume (and --force) take the last one.
  REQUIRE(rlx_in(tmp.str(), q + " --resume", out) == 0);
  CHECK_THAT(out, Catch::Contains("(already finished)") &&
                      Catch::Contains("-> runs/cartpole-gym-q-learning_3/seed0"));
  CHECK_FALSE(fs::exists(tmp / "runs/cartpole-gym-q-learning_4"));
  // An explicit --out is used as it is.
  REQUIRE(rlx_in(tmp.str(), q + " --out mine", out) == 0);
  CHECK_THAT(out, Catch::Contains("-> mine/seed0") && !Catch::Contains("writing"));
}
