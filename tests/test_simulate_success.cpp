// Issue 37, item 8: rlx simulate reports the scenario's success_if (and the crane's secure
// grasp) in its table and in metrics.csv, as training and evaluation judge an episode.
#include <catch2/catch.hpp>
#include <string>

#include "results/table/csv.hpp"
#include "tests/cli_helpers.hpp"

using rlx::test::run_rlx;

namespace {

const std::string kSrc = RLX_SOURCE_DIR;

// The first line of `text` that contains `part` (without its newline), or "".
std::string line_with(const std::string& text, const std::string& part) {
  const auto at = text.find(part);
  if (at == std::string::npos) return "";
  const auto begin = text.rfind('\n', at);
  const auto b = begin == std::string::npos ? 0 : begin + 1;
  return text.substr(b, text.find('\n', at) - b);
}

}  // namespace

TEST_CASE("rlx simulate reports success_if and the crane's secure grasp", "[unit][cli][crane]") {
  const rlx::test::TempDir tmp("test_cli_sim_success", rlx::test::memory_temp_root());
  const std::string dir = tmp.str() + "/sim";
  std::string out;
  REQUIRE(run_rlx("simulate " + kSrc +
                      "/scenarios/crane/policy_a.yaml --policy grasp --policy "
                      "zero --out " +
                      dir,
                  out) == 0);
  CHECK_THAT(out, Catch::Contains("peak_input  success  secure\n"));
  CHECK_THAT(line_with(out, "grasp "), Catch::EndsWith("  yes     yes"));
  CHECK_THAT(line_with(out, "zero "), Catch::EndsWith("   no      no"));
  const rlx::CsvTable m = rlx::read_csv_file(dir + "/metrics.csv");
  REQUIRE(m.header.size() >= 2);
  CHECK(m.header[m.header.size() - 2] == "success");
  CHECK(m.header.back() == "secure");
  CHECK(m.rows[0].back() == "1");
  CHECK(m.rows[0][m.header.size() - 2] == "1");
  CHECK(m.rows[1].back() == "0");

  // Without success_if: no success column.
  REQUIRE(run_rlx("simulate " + kSrc + "/scenarios/pendulum/gym.yaml --steps 5 --out " + dir + "2",
                  out) == 0);
  CHECK_THAT(line_with(out, "peak_input"), !Catch::Contains("success"));
  CHECK(rlx::read_csv_file(dir + "2/metrics.csv").header.back() != "success");
}
