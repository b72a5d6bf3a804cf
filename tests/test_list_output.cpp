// Issue 37, item 9: rlx list keeps its columns apart (long learner names, long defaults).
#include <catch2/catch.hpp>
#include <string>

#include "tests/cli_helpers.hpp"

using rlx::test::run_rlx;

namespace {

// The first line of `text` that contains `part` (without its newline), or "".
std::string line_with(const std::string& text, const std::string& part) {
  const auto at = text.find(part);
  if (at == std::string::npos) return "";
  const auto begin = text.rfind('\n', at);
  const auto b = begin == std::string::npos ? 0 : begin + 1;
  return text.substr(b, text.find('\n', at) - b);
}

}  // namespace

TEST_CASE("rlx list keeps its columns apart", "[unit][cli]") {
  std::string out;
  REQUIRE(run_rlx("list learners", out) == 0);
  // Every summary starts in the same column, after the longest name (dqn_continuous).
  CHECK_THAT(out, Catch::Contains("\ndqn_continuous DQN as seed 002") &&
                      Catch::Contains("\nsac            Soft Actor-Critic"));
  REQUIRE(run_rlx("list rewards", out) == 0);
  CHECK_THAT(line_with(out, "3.141592653589793"),
             Catch::Contains("default 3.141592653589793 ") && Catch::Contains(" s_theta"));
}
