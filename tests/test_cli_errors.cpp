// Issue 37, items 3 and 4: command-line mistakes are answered like scenario mistakes: one
// line naming the command, what was wrong and the nearest valid choice, exit 2, nothing run.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>

#include "tests/cli_helpers.hpp"

using rlx::test::run_rlx;

namespace {

const std::string kSrc = RLX_SOURCE_DIR;
const std::string kQ = kSrc + "/scenarios/cartpole/gym_q_learning.yaml";

// `rlx ARGS` exits 2 with one line on stdout+stderr that contains every part of `says`.
void check_one_line_error(const std::string& args, const std::vector<std::string>& says) {
  INFO("rlx " << args);
  std::string out;
  CHECK(run_rlx(args, out) == 2);
  INFO(out);
  CHECK(out.rfind("error: ", 0) == 0);
  CHECK(std::count(out.begin(), out.end(), '\n') == 1);
  for (const auto& part : says) CHECK_THAT(out, Catch::Contains(part));
}

}  // namespace

TEST_CASE("an out-of-range --seed is refused, never replaced", "[unit][cli]") {
  for (const std::string& cmd :
       {"train " + kQ, std::string("eval x.safetensors"), "simulate " + kQ}) {
    for (const std::string seed : {"-1", "99999999999999999999", "1e9", "2147483648", "0x10"})
      check_one_line_error(cmd + " --seed " + seed,
                           {"--seed", "'" + seed + "' is not a seed", "[0, 2147483647]"});
  }
  // The largest seed train.seeds takes is taken here too.
  std::string out;
  CHECK(run_rlx("simulate " + kQ + " --policy zero --steps 2 --seed 2147483647", out) == 0);
}

TEST_CASE("command-line errors are one line with the nearest valid choice, exit 2", "[unit][cli]") {
  // An option that is a scenario key: the --set that sets it.
  check_one_line_error("train " + kQ + " --steps 1000",
                       {"rlx train: unknown option --steps", "--set train.steps=1000"});
  check_one_line_error("train " + kQ + " --steps=1000", {"--set train.steps=1000"});
  check_one_line_error("sweep g.yaml --gamma 0.9", {"--set learner.gamma=0.9"});
  check_one_line_error("train " + kQ + " --seeds 3",
                       {"did you mean '--seed'?", "--set train.seeds=3"});
  // Any other unknown option: the nearest option of that command.
  check_one_line_error("train " + kQ + " --ouf d", {"unknown option --ouf", "'--out'"});
  // A category, a command, a format: did you mean, and the valid ones.
  check_one_line_error("list plant", {"rlx list: unknown category 'plant' (did you mean 'plants'?)",
                                      "plants, rewards, learners, integrators"});
  check_one_line_error("list", {"rlx list: missing what", "plants | rewards"});
  check_one_line_error("trian " + kQ, {"unknown command 'trian' (did you mean 'train'?)"});
  check_one_line_error("", {"name a command", "list, validate, simulate, train"});
  check_one_line_error("plot", {"rlx plot: name one of curves"});
  check_one_line_error("export x --out o --format zip", {"unknown format 'zip'", "c, npz"});
  check_one_line_error("--log-level verbose list plants", {"unknown log level 'verbose'"});
  // CLI11's own wording, on one line.
  check_one_line_error("eval x --episodes 1e3", {"rlx eval: --episodes", "1e3"});
  check_one_line_error("export x", {"missing required option --out"});
  check_one_line_error("train a.yaml b.yaml c.yaml",
                       {"rlx train: unexpected arguments b.yaml c.yaml"});
  check_one_line_error("simulate x --label", {"rlx simulate: --label"});
}

TEST_CASE("--help names the program rlx, not the binary's path", "[unit][cli]") {
  std::string out;
  CHECK(run_rlx("--help", out) == 0);
  CHECK_THAT(out, Catch::Contains("Usage: rlx [OPTIONS] SUBCOMMAND"));
  CHECK(run_rlx("train --help", out) == 0);
  CHECK_THAT(out, Catch::Contains("Usage: rlx train ") && !Catch::Contains(RLX_BINARY));
}
