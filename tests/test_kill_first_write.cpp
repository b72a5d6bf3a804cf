// Issue 37, item 1: a command killed at its very first write (after the bytes, after the
// fsync, or after the rename of its first file) can be run again, and train and sweep can be
// resumed, into the files of a run never killed, with no temporary left. Before, a sweep
// killed while writing sweep.json left only sweep.json.tmp.<pid>, and both --resume and a
// fresh run refused the directory ("exists and is not empty"); a run killed writing
// config.yaml was "already holds a run"; simulate, export and report left their temporaries
// behind for good.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using rlx::test::read_file;
using rlx::test::run_rlx;

namespace {

const std::string kSrc = RLX_SOURCE_DIR;
const std::string kQ = kSrc + "/scenarios/cartpole/gym_q_learning.yaml";
const std::string kPpo = kSrc + "/scenarios/pendulum/gym_ppo.yaml";
const std::string kTinyTrain =
    " --set train.steps=600 --set train.checkpoint_every=200 --set 'train.seeds=[0]'"
    " --set 'train.eval={every: 300, episodes: 2}' -q";

// The three moments of a file's write that a kill can hit (core/io/fault_injection.hpp).
const char* const kStages[] = {"RLX_TEST_KILL_AFTER_WRITE", "RLX_TEST_KILL_AFTER_FSYNC",
                               "RLX_TEST_KILL_AFTER_RENAME"};

// `rlx ARGS` with `env` set; true when SIGKILL ended it.
bool killed_by(const std::string& env, const std::string& args) {
  std::string output;
  const int status =
      rlx::test::run_shell("env " + env + " " + RLX_BINARY + " " + args + " 2>&1", output);
  const int code = WIFSIGNALED(status) ? 128 + WTERMSIG(status)
                   : WIFEXITED(status) ? WEXITSTATUS(status)
                                       : -1;
  return code == 128 + 9;
}

std::vector<std::string> temporaries(const std::string& dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos)
      out.push_back(e.path().string());
  return out;
}

// Every file below `ref` has the same bytes below `dir`, but for wall-clock times: run.log
// and timing.csv are not compared, summary.json and result.json without their time fields.
void check_same_files(const std::string& dir, const std::string& ref) {
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(ref)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    const std::string mine = dir + "/" + fs::relative(e.path(), ref).string();
    INFO(mine);
    REQUIRE(fs::exists(mine));
    ++files;
    if (name == "run.log" || name == "timing.csv") continue;
    if (name == "summary.json" || name == "result.json") {
      auto j = nlohmann::json::parse(read_file(mine)),
           k = nlohmann::json::parse(read_file(e.path().string()));
      for (const char* f : {"wall_s", "steps_per_s", "time_split_s"}) j.erase(f), k.erase(f);
      CHECK(j == k);
      continue;
    }
    CHECK(read_file(mine) == read_file(e.path().string()));
  }
  CHECK(files > 0);
  CHECK(temporaries(dir).empty());
}

std::string tiny_grid(const std::string& dir) {
  const std::string path = dir + "/tiny_grid.yaml";
  std::ofstream(path) << "name: tiny\nbase: " << kQ
                      << "\nset:\n  train.steps: 600\n  train.checkpoint_every: 300\n"
                         "  train.eval: {every: 300, episodes: 2}\n"
                         "grid:\n  learner.learning_rate: [0.5, 0.1]\nseeds: 1\n"
                         "metrics:\n  - eval.mean_return\n";
  return path;
}

}  // namespace

TEST_CASE("train and sweep killed at their first write rerun and resume", "[unit][reliability]") {
  const rlx::test::TempDir tmp("test_kill_first", rlx::test::memory_temp_root());
  const std::string grid = tiny_grid(tmp.str());
  struct Command {
    std::string args;  // without --out
    std::string out;   // the reference's directory
  };
  const std::vector<Command> commands = {
      {"train " + kQ + kTinyTrain, tmp.str() + "/train_ref"},
      {"sweep " + grid + " --jobs 1 -q", tmp.str() + "/sweep_ref"}};
  std::string out;
  for (const auto& c : commands) REQUIRE(run_rlx(c.args + " --out " + c.out, out) == 0);
  int k = 0;
  for (const auto& c : commands)
    for (const char* stage : kStages)
      for (const bool resume : {false, true}) {
        const std::string dir = tmp.str() + "/k" + std::to_string(++k);
        INFO(c.args << " killed by " << stage << "=1" << (resume ? ", then --resume" : ""));
        REQUIRE(killed_by(std::string(stage) + "=1", c.args + " --out " + dir));
        const bool renamed = std::string(stage) == "RLX_TEST_KILL_AFTER_RENAME";
        CHECK(temporaries(dir).size() == (renamed ? 0U : 1U));
        if (!resume && renamed) {
          // The first file is whole: the run has begun, and a rerun says to resume it.
          CHECK(run_rlx(c.args + " --out " + dir, out) == 2);
          CHECK_THAT(out, Catch::Contains("--resume"));
          continue;
        }
        REQUIRE(run_rlx(c.args + " --out " + dir + (resume ? " --resume" : ""), out) == 0);
        check_same_files(dir, c.out);
      }
}

TEST_CASE("simulate, export and report killed at their first write rerun cleanly",
          "[unit][reliability]") {
  const rlx::test::TempDir tmp("test_kill_first_out", rlx::test::memory_temp_root());
  const std::string run = tmp.str() + "/run";
  std::string out;
  REQUIRE(run_rlx("train " + kPpo +
                      " --set train.steps=256 --set learner.n_steps=128 --set train.n_envs=1"
                      " --set 'train.seeds=[0]' --set 'train.eval={every: 256, episodes: 1}' -q"
                      " --out " +
                      run,
                  out) == 0);
  const std::string ckpt = run + "/seed0/checkpoint.safetensors";
  // DIR stands for the output directory.
  const std::vector<std::string> commands = {
      "simulate " + kPpo + " --policy zero --policy random --policy " + ckpt +
          " --steps 50 --out DIR",
      "export " + ckpt + " --out DIR", "export " + ckpt + " --format npz --out DIR",
      "report " + run + " --out DIR/report.html"};
  auto with_dir = [](std::string args, const std::string& dir) {
    for (auto at = args.find("DIR"); at != std::string::npos; at = args.find("DIR", at))
      args.replace(at, 3, dir);
    return args;
  };
  int k = 0;
  for (const auto& c : commands) {
    const std::string ref = tmp.str() + "/ref" + std::to_string(k);
    fs::create_directories(ref);
    REQUIRE(run_rlx(with_dir(c, ref), out) == 0);
    for (const char* stage : kStages) {
      const std::string dir = tmp.str() + "/k" + std::to_string(++k);
      fs::create_directories(dir);
      INFO(c << " killed by " << stage << "=1");
      REQUIRE(killed_by(std::string(stage) + "=1", with_dir(c, dir)));
      if (std::string(stage) != "RLX_TEST_KILL_AFTER_RENAME") CHECK(!temporaries(dir).empty());
      REQUIRE(run_rlx(with_dir(c, dir), out) == 0);
      check_same_files(dir, ref);
    }
  }
}
