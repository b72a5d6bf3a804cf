#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "results/sweep/sweep_table.hpp"
#include "results/table/diff.hpp"
#include "results/table/statistics.hpp"

using namespace rlx;

namespace {

// The cell of `column` in the row whose first cells are `lead`, via the CSV parser of diff.
std::string cell(const CsvTable& t, const std::vector<std::string>& lead,
                 const std::string& column) {
  std::size_t col = 0;
  while (col < t.header.size() && t.header[col] != column) ++col;
  REQUIRE(col < t.header.size());
  for (const auto& row : t.rows)
    if (std::equal(lead.begin(), lead.end(), row.begin())) return row[col];
  FAIL("no row starts with " + lead[0]);
  return {};
}

}  // namespace

TEST_CASE("student_t975 matches the t table and tends to the normal quantile", "[unit][sweep]") {
  // Two-sided 95 % critical values of Student's t, dof 1..30, to 4 decimals.
  const double table[30] = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060,
                            2.2622,  2.2281, 2.2010, 2.1788, 2.1604, 2.1448, 2.1314, 2.1199,
                            2.1098,  2.1009, 2.0930, 2.0860, 2.0796, 2.0739, 2.0687, 2.0639,
                            2.0595,  2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  for (int dof = 1; dof <= 30; ++dof) {
    INFO("dof " << dof);
    CHECK(std::abs(student_t975(dof) - table[dof - 1]) < 1e-4);
  }
  // More digits (mpmath, inverse regularised incomplete beta) on both sides of the switch
  // from the exact series to the Cornish-Fisher expansion at dof 1000.
  CHECK(student_t975(3) == Approx(3.1824463052837096).epsilon(1e-13));
  CHECK(student_t975(31) == Approx(2.0395134463964085).epsilon(1e-13));
  CHECK(student_t975(1000) == Approx(1.9623390808264085).epsilon(1e-12));
  CHECK(student_t975(1001) == Approx(1.9623367052808799).epsilon(1e-12));
  CHECK(student_t975(1000000) == Approx(1.959963984540054).epsilon(1e-5));
  CHECK_THROWS_AS(student_t975(0), std::invalid_argument);
}

TEST_CASE("mean, sample std and the t half-width of a small sample", "[unit][sweep]") {
  const std::vector<double> v = {1, 2, 3, 4};
  CHECK(mean_of(v) == 2.5);
  CHECK(sample_std(v) == Approx(1.2909944487358056).epsilon(1e-15));
  // t_{0.975,3} s / sqrt(4) = 3.18245 * 1.29099 / 2
  CHECK(ci95_half_width(v) == Approx(2.0542602567605220).epsilon(1e-13));
  CHECK(sample_std({7.0}) == 0.0);
  CHECK(std::isnan(ci95_half_width({7.0})));
  CHECK(std::isnan(mean_of({})));
}

TEST_CASE("the bootstrap interval is deterministic and covers the difference", "[unit][sweep]") {
  const std::vector<double> a = {10.1, 9.8, 10.3, 10.0, 9.9};
  const std::vector<double> b = {5.2, 4.9, 5.0, 5.1};
  const Interval i1 = bootstrap_mean_diff_ci95(a, b, 42);
  const Interval i2 = bootstrap_mean_diff_ci95(a, b, 42);
  CHECK(i1.lo == i2.lo);
  CHECK(i1.hi == i2.hi);
  const Interval i3 = bootstrap_mean_diff_ci95(a, b, 43);
  CHECK((i3.lo != i1.lo || i3.hi != i1.hi));
  const double diff = mean_of(a) - mean_of(b);  // 4.93
  CHECK(i1.lo < diff);
  CHECK(diff < i1.hi);
  CHECK(i1.lo > 0.0);
  // The resampled means stay within the samples' ranges: diff in [9.8 - 5.2, 10.3 - 4.9].
  CHECK(i1.lo >= 4.6);
  CHECK(i1.hi <= 5.4);

  const Interval same = bootstrap_mean_diff_ci95(a, a, 7);
  CHECK(same.lo < 0.0);
  CHECK(same.hi > 0.0);
  CHECK(std::isnan(bootstrap_mean_diff_ci95({}, b, 1).lo));
}

TEST_CASE("table.csv: exact text, empty cells where undefined", "[unit][sweep]") {
  SweepTableInput in;
  in.title = "lr sweep";
  in.keys = {"lr"};
  in.settings = {{"0.1"}, {"0.01"}};
  in.metrics = {"return"};
  in.values = {{{1, 2, 3, 4}}, {{5}}};
  in.trials = {4, 2};
  in.failed = {0, 1};
  const SweepTables t = build_sweep_tables(in);
  // ci95 is within an ulp of the mpmath value 2.05426025676052193 (t975 checked above to
  // 1e-13); the text pins this implementation's bytes.
  CHECK(t.csv ==
        "lr,trials,failed,return.mean,return.std,return.ci95,return.n,return.min,return.max\n"
        "0.1,4,0,2.5,1.2909944487358056,2.0542602567605215,4,1,4\n"
        "0.01,2,1,5,,,1,5,5\n");
  CHECK(t.md ==
        "# lr sweep\n\n"
        "| lr | n | return |\n"
        "| --- | ---: | ---: |\n"
        "| 0.1 | 4 | 2.5 ± 2.054 |\n"
        "| 0.01 | 1 (1 failed) | 5 |\n"
        "\nmean ± half-width of the 95 % Student-t confidence interval over seeds.\n");

  in.values[1][0].clear();  // every trial of a setting failed
  in.failed[1] = 2;
  const SweepTables e = build_sweep_tables(in);
  CHECK(e.csv.find("\n0.01,2,2,,,,0,,\n") != std::string::npos);
  CHECK(e.md.find("| 0.01 | 0 (2 failed) | - |") != std::string::npos);
  CHECK(e.csv.find("nan") == std::string::npos);
}

TEST_CASE("table rows follow the rows keys, then the grid order of first appearance",
          "[unit][sweep]") {
  SweepTableInput in;
  in.keys = {"a", "b"};
  // Values appear as a: y before x, b: q before p; neither is lexical order.
  in.settings = {{"y", "q"}, {"y", "p"}, {"x", "q"}, {"x", "p"}};
  in.metrics = {"m"};
  in.values = {{{1}}, {{2}}, {{3}}, {{4}}};
  in.trials = {1, 1, 1, 1};
  in.failed = {0, 0, 0, 0};
  in.rows = {"b"};
  const CsvTable t = parse_csv(build_sweep_tables(in).csv, "table.csv");
  REQUIRE(t.header.size() > 2);
  CHECK(t.header[0] == "b");
  CHECK(t.header[1] == "a");
  REQUIRE(t.rows.size() == 4);
  const std::vector<std::vector<std::string>> lead = {
      {"q", "y", "1"}, {"q", "x", "1"}, {"p", "y", "1"}, {"p", "x", "1"}};
  for (std::size_t r = 0; r < 4; ++r) {
    CHECK(t.rows[r][0] == lead[r][0]);
    CHECK(t.rows[r][1] == lead[r][1]);
  }
  CHECK(t.rows[1][4] == "3");  // m.mean of setting (x, q)
}

TEST_CASE("baseline comparison labels higher, lower, tie and the baseline row", "[unit][sweep]") {
  SweepTableInput in;
  in.title = "algos";
  in.keys = {"algo", "env"};
  in.settings = {{"ppo", "e1"}, {"sac", "e1"}, {"td3", "e1"},
                 {"ppo", "e2"}, {"sac", "e2"}, {"td3", "e2"}};
  in.metrics = {"return"};
  const std::vector<double> ppo1 = {1.0, 1.1, 0.9, 1.0}, ppo2 = {2.0, 2.1, 1.9, 2.2};
  in.values = {{ppo1}, {{5.0, 5.1, 4.9, 5.2}}, {ppo1}, {ppo2}, {{0.1, 0.2, 0.0, 0.1}}, {{3.0}}};
  in.trials = {4, 4, 4, 4, 4, 1};
  in.failed = {0, 0, 0, 0, 0, 0};
  in.baseline = {{"algo", "ppo"}};
  const SweepTables out = build_sweep_tables(in);
  const CsvTable t = parse_csv(out.csv, "table.csv");
  CHECK(cell(t, {"ppo", "e1"}, "return.vs_baseline") == "baseline");
  CHECK(cell(t, {"ppo", "e1"}, "return.diff").empty());
  CHECK(cell(t, {"ppo", "e1"}, "return.diff_lo").empty());
  CHECK(cell(t, {"sac", "e1"}, "return.vs_baseline") == "higher");
  CHECK(std::stod(cell(t, {"sac", "e1"}, "return.diff")) == Approx(4.05));
  CHECK(std::stod(cell(t, {"sac", "e1"}, "return.diff_lo")) > 3.8);
  CHECK(std::stod(cell(t, {"sac", "e1"}, "return.diff_hi")) < 4.3);
  CHECK(cell(t, {"td3", "e1"}, "return.vs_baseline") == "tie");  // same data as ppo
  CHECK(cell(t, {"sac", "e2"}, "return.vs_baseline") == "lower");
  // n == 1: the difference exists, its bootstrap interval does not.
  CHECK(std::stod(cell(t, {"td3", "e2"}, "return.diff")) == Approx(0.95));
  CHECK(cell(t, {"td3", "e2"}, "return.diff_lo").empty());
  CHECK(cell(t, {"td3", "e2"}, "return.std").empty());
  CHECK(cell(t, {"td3", "e2"}, "return.ci95").empty());
  CHECK(cell(t, {"td3", "e2"}, "return.vs_baseline").empty());

  CHECK(out.md.find("| algo | env | n | return | return vs baseline |") != std::string::npos);
  CHECK(out.md.find("| td3 | e2 | 1 | 3 | +0.95 |") != std::string::npos);
  CHECK(out.md.find("| ppo | e1 | 4 | 1 ± 0.1299 | baseline |") != std::string::npos);
  CHECK(out.md.find("| sac | e1 | 4 | 5.05 ± 0.2054 | +4.05 [") != std::string::npos);
  CHECK(out.md.find("] *|") == std::string::npos);
  CHECK(out.md.find("] * |") != std::string::npos);
  CHECK(out.md.find("vs baseline (algo=ppo)") != std::string::npos);

  SECTION("the same seed gives the same bytes; another seed other intervals") {
    CHECK(build_sweep_tables(in).csv == out.csv);
    in.bootstrap_seed += 1;
    CHECK(build_sweep_tables(in).csv != out.csv);
  }
}

TEST_CASE("invalid rows, baselines and shapes are rejected", "[unit][sweep]") {
  SweepTableInput in;
  in.keys = {"algo", "env"};
  in.settings = {{"ppo", "e1"}, {"sac", "e1"}, {"sac", "e2|x"}};
  in.metrics = {"return"};
  in.values = {{{1.0}}, {{2.0}}, {{3.0}}};
  in.trials = {1, 1, 1};
  in.failed = {0, 0, 0};
  CHECK(build_sweep_tables(in).md.find("| sac | e2\\|x | 1 | 3 |") != std::string::npos);

  in.rows = {"seed"};
  CHECK_THROWS_WITH(build_sweep_tables(in),
                    Catch::Contains("'seed'") && Catch::Contains("algo, env"));
  in.rows = {};
  in.baseline = {{"lr", "1"}};
  CHECK_THROWS_WITH(build_sweep_tables(in),
                    Catch::Contains("'lr'") && Catch::Contains("algo, env"));
  in.baseline = {{"algo", "a2c"}};
  CHECK_THROWS_WITH(build_sweep_tables(in), Catch::Contains("algo=a2c"));
  // ppo exists for e1 but not for e2|x.
  in.baseline = {{"algo", "ppo"}};
  CHECK_THROWS_WITH(build_sweep_tables(in), Catch::Contains("no setting has algo=ppo, env=e2|x"));

  in.baseline = {};
  in.trials = {1, 1};
  CHECK_THROWS_AS(build_sweep_tables(in), std::invalid_argument);
  in.trials = {1, 1, 1};
  in.values[2] = {};
  CHECK_THROWS_AS(build_sweep_tables(in), std::invalid_argument);
}
