// Issue 16, items 4, 6 and 8: bad input that escaped the rules. --out a file or under /proc,
// a CSV given as a checkpoint, training into a run directory that exists, a --resume of a
// changed scenario, oversized inputs (files, seeds, settings, envs) and an observation entry
// that is two formulas: each a clean exit 2 naming what is wrong, with nothing written.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/config/schema.hpp"
#include "learners/registry.hpp"
#include "rewards/registry.hpp"
#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using rlx::test::read_file;
using rlx::test::run_rlx;
using rlx::test::write_text;

namespace {

const std::string kSrc = RLX_SOURCE_DIR;
const std::string kQ = kSrc + "/scenarios/cartpole/gym_q_learning.yaml";
const std::string kGolden = kSrc + "/scenarios/ci/golden_grid.yaml";
const std::string kShort =
    " --set train.steps=600 --set 'train.seeds=[0]' --set 'train.eval={every: 300, episodes: 2}' "
    "-q";

}  // namespace

TEST_CASE("--out that is a file or under /proc is exit 2 with a message, for every command",
          "[unit][reliability][cli]") {
  const rlx::test::TempDir tmp("test_rel16_out", rlx::test::memory_temp_root());
  const std::string& d = tmp.str();
  std::string out;
  REQUIRE(run_rlx("train " + kQ + kShort + " --out " + d + "/run", out) == 0);
  const std::string ckpt = d + "/run/seed0/checkpoint.safetensors";
  write_text(d + "/afile", "x\n");
  for (const std::string& bad : {d + "/afile", d + "/afile/sub", std::string("/proc/rlx_out")}) {
    INFO(bad);
    CHECK(run_rlx("train " + kQ + kShort + " --out " + bad, out) == 2);
    CHECK_THAT(out,
               Catch::Contains(bad.substr(0, bad.find("/sub"))) && !Catch::Contains("terminate"));
    CHECK(run_rlx("sweep " + kGolden + " --set train.steps=300 -q --out " + bad, out) == 2);
    CHECK_THAT(out, Catch::Contains(bad.substr(0, bad.find("/sub"))));
    CHECK(run_rlx("eval " + ckpt + " --episodes 1 --out " + bad, out) == 2);
    CHECK_THAT(out, Catch::Contains(bad.substr(0, bad.find("/sub"))));
  }
  CHECK(read_file(d + "/afile") == "x\n");
}

TEST_CASE("every integer option refuses 1.5 instead of truncating it", "[unit][reliability]") {
  int checked = 0;
  auto check = [&](const std::vector<rlx::OptionInfo>& params, const std::string& owner) {
    for (const auto& p : params) {
      if (p.kind != rlx::OptionKind::integer) continue;
      INFO(owner << " " << p.name);
      CHECK_THROWS_WITH(rlx::check_option_values(params, {{p.name, "1.5"}}, "x", owner),
                        Catch::Contains("whole number"));
      ++checked;
    }
  };
  for (const auto& l : rlx::learner_registry()) check(l.params, "learner " + l.name);
  for (const auto& r : rlx::reward_registry()) check(r.params, "reward " + r.name);
  CHECK(checked > 10);
  // The scenario's own counts.
  std::string out;
  for (const char* key :
       {"train.steps=1.5", "train.eval.every=100.5", "train.eval.episodes=2.5", "train.n_envs=1.5",
        "train.checkpoint_every=10.5", "env.max_steps=3.5", "train.episodes=7.5", "train.seeds=2.5",
        "learner.bins=[1, 1, 6.5, 12]"}) {
    INFO(key);
    CHECK(run_rlx("validate " + kQ + " --set '" + key + "'", out) == 2);
    CHECK_THAT(out, Catch::Contains(std::string(key).substr(0, std::string(key).find('='))));
  }
}

TEST_CASE("simulate --steps 0 or -3 is refused", "[unit][reliability][cli]") {
  std::string out;
  CHECK(run_rlx("simulate " + kQ + " --steps 0", out) == 2);
  CHECK_THAT(out, Catch::Contains("--steps"));
  CHECK(run_rlx("simulate " + kQ + " --steps -3", out) == 2);
  CHECK_THAT(out, Catch::Contains("--steps: Value -3 not in range 1 to 1000000000"));
  // Counts of the other commands name their range too, not the largest double.
  CHECK(run_rlx("sweep " + kQ + " --jobs -1", out) == 2);
  CHECK_THAT(out, Catch::Contains("--jobs: Value -1 not in range 0 to 4096"));
}

TEST_CASE("a CSV given as a checkpoint is 'not a safetensors file'", "[unit][reliability][cli]") {
  const rlx::test::TempDir tmp("test_rel16_csv", rlx::test::memory_temp_root());
  std::string out;
  REQUIRE(run_rlx("train " + kQ + kShort + " --out " + tmp.str() + "/run", out) == 0);
  const std::string csv = tmp.str() + "/run/seed0/episodes.csv";
  CHECK(run_rlx("eval " + csv, out) == 2);
  CHECK_THAT(out, Catch::Contains(csv) && Catch::Contains("not a safetensors file"));
  CHECK(run_rlx("simulate " + kQ + " --steps 5 --policy " + csv, out) == 2);
  CHECK_THAT(out, Catch::Contains("not a safetensors file"));
}

TEST_CASE("train refuses a run directory that exists unless --resume or --force",
          "[unit][reliability][cli][resume]") {
  const rlx::test::TempDir tmp("test_rel16_force", rlx::test::memory_temp_root());
  const std::string run = tmp.str() + "/run";
  std::string out;
  REQUIRE(run_rlx("train " + kQ + kShort + " --out " + run, out) == 0);
  const std::string episodes = read_file(run + "/seed0/episodes.csv");
  write_text(run + "/seed0/eval.csv", "stale\n");  // what `rlx eval --out` left there
  CHECK(run_rlx("train " + kQ + kShort + " --set learner.gamma=0.9 --out " + run, out) == 2);
  CHECK_THAT(out, Catch::Contains(run + "/seed0") && Catch::Contains("--resume") &&
                      Catch::Contains("--force"));
  CHECK(read_file(run + "/seed0/episodes.csv") == episodes);  // untouched
  CHECK(run_rlx("train " + kQ + kShort + " --out " + run + " --resume --force", out) == 2);
  CHECK(run_rlx("train " + kQ + kShort + " --set learner.gamma=0.9 --out " + run + " --force",
                out) == 0);
  CHECK_FALSE(fs::exists(run + "/seed0/eval.csv"));
  CHECK(read_file(run + "/seed0/episodes.csv") != episodes);
  CHECK_THAT(read_file(run + "/seed0/config.yaml"), Catch::Contains("gamma: 0.9"));
}

TEST_CASE("a refused --resume names the key that differs; a raised train.steps extends the run",
          "[unit][reliability][cli][resume]") {
  const rlx::test::TempDir tmp("test_rel16_extend", rlx::test::memory_temp_root());
  const std::string run = tmp.str() + "/run", ref = tmp.str() + "/ref";
  std::string out;
  REQUIRE(run_rlx("train " + kQ + kShort + " --out " + run, out) == 0);
  CHECK(run_rlx("train " + kQ + kShort + " --set learner.gamma=0.9 --out " + run + " --resume",
                out) == 2);
  CHECK_THAT(out, Catch::Contains("learner.gamma is 0.999 in the checkpoint, 0.9 now"));
  CHECK(run_rlx("train " + kQ + kShort + " --set train.steps=300 --out " + run + " --resume",
                out) == 2);
  CHECK_THAT(out, Catch::Contains("train.steps 300 is below the step the checkpoint reached"));
  CHECK(run_rlx("train " + kQ + kShort + " --out " + run + " --resume", out) == 0);
  CHECK_THAT(out, Catch::Contains("already finished"));

  // 600 steps extended to 1200 equal 1200 steps in one go (tabular Q-learning schedules by
  // episode, not by budget).
  const std::string longer = kShort + " --set train.steps=1200";
  REQUIRE(run_rlx("train " + kQ + longer + " --out " + ref, out) == 0);
  CHECK(run_rlx("train " + kQ + longer + " --out " + run + " --resume", out) == 0);
  CHECK_THAT(out, Catch::Contains("1200 steps") && !Catch::Contains("already finished"));
  for (const char* f : {"episodes.csv", "evals.csv", "checkpoint.safetensors", "complete.json"})
    CHECK(read_file(run + "/seed0/" + f) == read_file(ref + "/seed0/" + f));
  CHECK(nlohmann::json::parse(read_file(run + "/seed0/summary.json"))["steps"] == 1200);
}

TEST_CASE("oversized inputs are refused with the limit, before memory grows",
          "[unit][reliability][cli]") {
  const rlx::test::TempDir tmp("test_rel16_size", rlx::test::memory_temp_root());
  const std::string& d = tmp.str();
  std::string out;
  // At most 1 GiB of address space: reading /dev/zero into memory fails the test, not the box.
  const std::string limited = "sh -c '" + rlx::test::ulimit_prefix(1048576) +
                              "exec \"$0\" \"$@\"' " + std::string(RLX_BINARY);
  auto run_limited = [&](const std::string& args) {
    const int status = rlx::test::run_shell(limited + " " + args + " 2>&1", out);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  CHECK(run_limited("validate /dev/zero") == 2);
  CHECK_THAT(out, Catch::Contains("/dev/zero") && Catch::Contains("16 MiB"));
  const std::string big = d + "/big.yaml";
  {
    std::ofstream f(big);
    const std::string line = "# " + std::string(1000, 'x') + "\n";
    for (int i = 0; i < 17 * 1024; ++i) f << line;
  }
  CHECK(run_limited("validate " + big) == 2);
  CHECK_THAT(out, Catch::Contains(big) && Catch::Contains("16 MiB"));

  // Seeds, settings, envs.
  const std::string grid = d + "/seeds.yaml";
  write_text(grid, "name: g\nbase: " + kQ +
                       "\ngrid: {learner.gamma: [0.9]}\nseeds: 1e9\nmetrics: [eval.mean_return]\n");
  CHECK(run_limited("validate " + grid) == 2);
  CHECK_THAT(out, Catch::Contains(grid + ":4:") && Catch::Contains("at most 10000 seeds"));
  write_text(grid,
             "name: g\nbase: /dev/zero\ngrid: {learner.gamma: [0.9]}\nseeds: 1\nmetrics: "
             "[eval.mean_return]\n");
  CHECK(run_limited("validate " + grid) == 2);
  CHECK_THAT(out, Catch::Contains("/dev/zero"));
  std::string axes;
  for (const char* k : {"gamma", "learning_rate", "learning_rate_final", "exploration_decay",
                        "learning_rate_decay", "exploration_initial_eps"})
    axes += std::string("  learner.") + k +
            ": [0.5, 0.51, 0.52, 0.53, 0.54, 0.55, 0.56, 0.57, "
            "0.58, 0.59]\n";
  write_text(grid, "name: g\nbase: " + kQ + "\ngrid:\n" + axes +
                       "seeds: 1\nmetrics: [eval.mean_return]\n");  // 10^6 settings
  CHECK(run_limited("validate " + grid) == 2);
  CHECK_THAT(out, Catch::Contains("more than 10000 settings"));
  CHECK(run_limited("validate " + kQ + " --set train.seeds=1000000000") == 2);
  CHECK_THAT(out, Catch::Contains("train.seeds") && Catch::Contains("at most 10000 seeds"));
  CHECK(run_limited("validate " + kSrc +
                    "/scenarios/pendulum/gym_ppo.yaml --set train.n_envs=1e6") == 2);
  CHECK_THAT(out, Catch::Contains("train.n_envs") && Catch::Contains("at most 4096"));
}

TEST_CASE("an observation entry of two formulas is an error naming it, not a shifted column",
          "[unit][reliability][cli]") {
  const rlx::test::TempDir tmp("test_rel16_obs", rlx::test::memory_temp_root());
  std::string text = read_file(kSrc + "/scenarios/pendulum/gym_sac.yaml");
  const auto at = text.find("observe:");
  REQUIRE(at != std::string::npos);
  const auto eol = text.find('\n', at);
  text.replace(at, eol - at, "observe: [\"cos(theta), sin(theta)\", omega]");
  const std::string scenario = tmp.str() + "/obs.yaml";
  write_text(scenario, text);
  std::string out;
  CHECK(run_rlx("validate " + scenario, out) == 2);
  CHECK_THAT(out, Catch::Contains(scenario + ":") && Catch::Contains("env.observe[0]") &&
                      Catch::Contains("more than one formula"));
  CHECK(run_rlx("simulate " + scenario + " --steps 3 --out " + tmp.str() + "/t.csv", out) == 2);
  CHECK_FALSE(fs::exists(tmp.str() + "/t.csv"));
  // Commas inside a call stay one formula.
  CHECK(run_rlx("validate " + kSrc +
                    "/scenarios/pendulum/gym_sac.yaml --set "
                    "'env.observe=[cos(theta), sin(theta), \"max(omega, 0)\"]'",
                out) == 0);
}
