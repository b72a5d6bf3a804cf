// rlx plot and rlx report from the command line: outputs, byte-identical reruns, and bad
// input (exit 2, a message naming the file and the nearest valid choice, nothing written).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "results/plot/learning_curves.hpp"
#include "tests/cli_helpers.hpp"
#include "tests/report_fixture.hpp"

using namespace rlx;
namespace fs = std::filesystem;

namespace {
const std::string kFixtures = std::string(RLX_SOURCE_DIR) + "/tests/fixtures/sim/";
}

TEST_CASE("rlx plot writes the same bytes in two processes", "[cli][plot]") {
  test::TempDir dir("plot_cli");
  test::make_tiny_train_run((dir / "run").string());
  std::string out;
  REQUIRE(test::run_rlx(
              "plot curves " + (dir / "run").string() + " --out " + (dir / "a/curves").string(),
              out) == 0);
  REQUIRE(test::run_rlx(
              "plot curves " + (dir / "run").string() + " --out " + (dir / "b/curves").string(),
              out) == 0);
  for (const char* f : {"curves.svg", "curves.png"}) {
    const std::string a = test::read_file((dir / "a" / f).string());
    CHECK(a.size() > 1000);
    CHECK(a == test::read_file((dir / "b" / f).string()));
  }
  REQUIRE(test::run_rlx("plot trajectory " + kFixtures + "pd.csv " + kFixtures +
                            "zero.csv --label PD --label zero --vars theta,u --out " +
                            (dir / "t.svg").string(),
                        out) == 0);
  CHECK(fs::exists(dir / "t.svg"));
  CHECK_FALSE(fs::exists(dir / "t.png"));
}

TEST_CASE("rlx plot and rlx report refuse bad input with exit 2 and write nothing", "[cli][plot]") {
  test::TempDir dir("plot_bad");
  std::string out;
  CHECK(test::run_rlx(
            "plot curves " + (dir / "missing").string() + " --out " + (dir / "x.svg").string(),
            out) == 2);
  CHECK_THAT(out, Catch::Contains("missing': no such directory"));
  CHECK(test::run_rlx("plot trajectory " + kFixtures + "pd.csv --vars tehta --out " +
                          (dir / "x.png").string(),
                      out) == 2);
  CHECK_THAT(
      out, Catch::Contains("pd.csv: no column 'tehta'") && Catch::Contains("did you mean 'theta'"));
  CHECK(test::run_rlx("plot trajectory " + kFixtures + "pd.csv --out " + (dir / "x.pdf").string(),
                      out) == 2);
  CHECK_THAT(out, Catch::Contains("valid: .svg, .png"));
  CHECK(test::run_rlx("plot trajectory " + kFixtures + "pd.csv --label a --label b --out " +
                          (dir / "x.svg").string(),
                      out) == 2);
  const std::string table = (dir / "table.csv").string();
  CHECK(test::run_rlx("plot table " + std::string(RLX_SOURCE_DIR) +
                          "/results/golden/golden_grid_table.csv --metric eval.mean_retrun --out " +
                          (dir / "x.svg").string(),
                      out) == 2);
  CHECK_THAT(out, Catch::Contains("golden_grid_table.csv: unknown metric 'eval.mean_retrun'") &&
                      Catch::Contains("did you mean 'eval.mean_return'"));
  fs::create_directories(dir / "empty");
  CHECK(test::run_rlx("report " + (dir / "empty").string(), out) == 2);
  CHECK_THAT(out, Catch::Contains("no evals.csv found"));
  CHECK(test::run_rlx("report " + (dir / "missing").string(), out) == 2);
  CHECK(fs::directory_iterator(dir / "empty") == fs::directory_iterator());
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::recursive_directory_iterator(dir.str())) ++files;
  CHECK(files == 1);  // only empty/
}

TEST_CASE("rlx report: one self-contained, deterministic page with every section", "[cli][plot]") {
  test::TempDir dir("report");
  const std::string run = (dir / "run").string();
  test::make_tiny_train_run(run);
  // A second simulate output whose cells are markup: it must arrive as text.
  fs::create_directories(dir / "run/evil");
  std::ofstream(dir / "run/evil/metrics.csv") << "policy,return\n\"<script>x</script>&\",1\n";
  std::string out;
  REQUIRE(test::run_rlx("report " + run, out) == 0);
  const std::string html = test::read_file(run + "/report.html");
  CHECK_THAT(html, Catch::Contains("<td>&lt;script&gt;x&lt;/script&gt;&amp;</td>"));
  REQUIRE(test::run_rlx("report " + run + " --out " + (dir / "again.html").string(), out) == 0);
  CHECK(html == test::read_file((dir / "again.html").string()));
  CHECK(html.find("://") == std::string::npos);  // no external URL of any kind
  CHECK(html.find("<script") == std::string::npos);
  for (const char* id :
       {"id=\"plot-curves\"", "id=\"plot-trajectories-sim\"", "id=\"table-seeds\"",
        "id=\"table-metrics-sim\"", "id=\"scenario-yaml\"", "id=\"table-evals-seed0\"",
        "id=\"table-evals-seed1\"", "id=\"table-summary-seed1\""})
    CHECK_THAT(html, Catch::Contains(id));
  CHECK_THAT(html, Catch::Contains("src=\"data:image/png;base64,iVBORw0KGgo"));  // PNG magic
  CHECK_THAT(html, Catch::Contains("<td>zero</td><td>-2.8151</td>"));            // metrics.csv
  CHECK(html.find("wall_s") == std::string::npos);  // wall clock left out: deterministic

  // A sweep: the golden grid's outputs.
  const std::string sweep = (dir / "sweep").string();
  REQUIRE(test::run_rlx("sweep " + std::string(RLX_SOURCE_DIR) +
                            "/scenarios/ci/golden_grid.yaml --quiet --jobs 2 --out " + sweep,
                        out) == 0);
  REQUIRE(test::run_rlx("report " + sweep, out) == 0);
  const std::string sh = test::read_file(sweep + "/report.html");
  for (const char* id : {"id=\"table-sweep\"", "id=\"table-results\"", "id=\"plot-curves\"",
                         "id=\"plot-table-0\"", "id=\"plot-table-3\"",
                         "id=\"plot-updates\""})  // the learner diagnostics of every trial
    CHECK_THAT(sh, Catch::Contains(id));
  CHECK_THAT(sh, Catch::Contains("learning_rate=0.1"));
}

TEST_CASE("rlx plot fit draws one recorded fit's loss per epoch, the mean over seeds",
          "[cli][plot][fit_curves]") {
  test::TempDir dir("plot_fit");
  // Two seeds, fits recorded at training steps 2 and 4, three epochs each.
  const std::string head = "train_step,epoch,window,loss,val_loss\n";
  for (int seed : {0, 1}) {
    fs::create_directories(dir / ("run/seed" + std::to_string(seed)));
    std::ofstream f(dir / ("run/seed" + std::to_string(seed)) / "fit_curves.csv");
    f << head;
    for (int step : {2, 4})
      for (int e = 1; e <= 3; ++e)
        f << step << "," << e << ",100," << 0.1 * e << "," << step + e + seed << "\n";
  }
  const auto last = read_learning_curves((dir / "run").string(), fit_curve_source("val_loss", -1));
  REQUIRE(last.size() == 1);
  REQUIRE(last[0].points.size() == 3);
  CHECK(last[0].points[0].steps == 1);
  CHECK(last[0].points[0].n == 2);
  CHECK(last[0].points[0].mean == Approx(5.5));  // (4 + 1 + 0, 4 + 1 + 1) / 2
  const auto second = read_learning_curves((dir / "run").string(), fit_curve_source("loss", 2));
  CHECK(second[0].points[2].mean == Approx(0.3));
  CHECK_THROWS_WITH(fit_curve_source("mae", -1), Catch::Contains("'val_loss'"));

  std::string out;
  REQUIRE(test::run_rlx(
              "plot fit " + (dir / "run").string() + " --out " + (dir / "fit.svg").string(), out) ==
          0);
  CHECK(test::read_file((dir / "fit.svg").string()).size() > 1000);
  CHECK(test::run_rlx(
            "plot fit " + (dir / "run").string() + " --fit 3 --out " + (dir / "bad.svg").string(),
            out) == 2);
  CHECK_THAT(out, Catch::Contains("fit_curves.csv: no rows with train_step = 3 (recorded: 2, 4)"));
  CHECK_FALSE(fs::exists(dir / "bad.svg"));
  CHECK(test::run_rlx(
            "plot fit " + (dir / "missing").string() + " --out " + (dir / "bad.svg").string(),
            out) == 2);
  fs::create_directories(dir / "nofits");
  CHECK(test::run_rlx(
            "plot fit " + (dir / "nofits").string() + " --out " + (dir / "bad.svg").string(),
            out) == 2);
  CHECK_THAT(out, Catch::Contains("no fit_curves.csv found"));
}
