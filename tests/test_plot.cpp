// The figures of rlx plot / rlx report on numbers: the learning-curve band against
// hand-computed Student-t intervals, trajectory panels and units, the table dot chart, and
// rendering that gives the same bytes for the same figure.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "results/plot/learning_curves.hpp"
#include "results/plot/plot_figure.hpp"
#include "results/plot/plot_output.hpp"
#include "results/plot/table_plot.hpp"
#include "results/plot/trajectory_plot.hpp"
#include "results/report/html.hpp"
#include "tests/cli_helpers.hpp"
#include "tests/png_pixels.hpp"

using namespace rlx;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

const std::string kFixtures = std::string(RLX_SOURCE_DIR) + "/tests/fixtures/sim/";

// Two-sided 95 % Student-t quantiles from a printed table (NIST/SEMATECH e-Handbook,
// 1.3.6.7.2), independent of the Boost-based student_t975.
constexpr double kT975Dof1 = 12.706204736174698, kT975Dof2 = 4.302652729696142;

}  // namespace

TEST_CASE("learning-curve band: mean and 95 % Student-t interval over the seeds at each step",
          "[unit][plot]") {
  // steps 100: {1, 3, 5}; 200: {3, 5, 10}; 300: {7, 9} (seed 2 stopped); 400: {8} alone.
  const std::vector<SeedCurve> seeds = {{"seed0", {100, 200, 300, 400}, {1, 3, 7, 8}},
                                        {"seed1", {100, 200, 300}, {3, 5, 9}},
                                        {"seed2", {100, 200}, {5, 10}}};
  const std::vector<CurvePoint> c = curve_over_seeds(seeds);
  REQUIRE(c.size() == 4);
  CHECK(c[0].steps == 100);
  CHECK(c[0].n == 3);
  CHECK(c[0].mean == Approx(3.0));
  // s = 2: half-width t s / sqrt(3)
  CHECK(c[0].hi - c[0].mean == Approx(kT975Dof2 * 2.0 / std::sqrt(3.0)).epsilon(1e-9));
  CHECK(c[0].mean - c[0].lo == Approx(kT975Dof2 * 2.0 / std::sqrt(3.0)).epsilon(1e-9));
  CHECK(c[1].mean == Approx(6.0));  // s^2 = (9 + 1 + 16) / 2 = 13
  CHECK(c[1].hi == Approx(6.0 + kT975Dof2 * std::sqrt(13.0) / std::sqrt(3.0)).epsilon(1e-9));
  CHECK(c[2].n == 2);
  CHECK(c[2].mean == Approx(8.0));  // s = sqrt(2)
  CHECK(c[2].lo == Approx(8.0 - kT975Dof1 * std::sqrt(2.0) / std::sqrt(2.0)).epsilon(1e-9));
  CHECK(c[3].n == 1);  // one seed: no band
  CHECK(c[3].lo == 8.0);
  CHECK(c[3].hi == 8.0);
}

TEST_CASE("learning curves are read from train runs and sweep trial groups", "[unit][plot]") {
  test::TempDir dir("plot_curves");
  write(dir / "run/seed0/evals.csv", "steps,mean_return,std_return\n10,1,0\n20,2,0\n");
  write(dir / "run/seed1/evals.csv", "steps,mean_return,std_return\n10,3,0\n20,4,0\n");
  write(dir / "run/seed10/evals.csv", "steps,mean_return,std_return\n10,5,0\n20,9,0\n");
  auto curves = read_learning_curves((dir / "run").string());
  REQUIRE(curves.size() == 1);
  REQUIRE(curves[0].seeds.size() == 3);
  CHECK(fs::path(curves[0].seeds[2].seed_dir).filename() == "seed10");  // numeric order
  CHECK(curves[0].points[1].mean == Approx(5.0));

  write(dir / "sw/trials/s000_lr=0.5/seed0/evals.csv", "steps,mean_return\n5,1\n");
  write(dir / "sw/trials/s001_lr=0.1/seed0/evals.csv", "steps,mean_return\n5,2\n");
  curves = read_learning_curves((dir / "sw").string());
  REQUIRE(curves.size() == 2);
  CHECK(curves[0].label == "lr=0.5");
  CHECK(curves[1].label == "lr=0.1");
  const Figure f = learning_curve_figure(curves, "t");
  REQUIRE(f.panels.size() == 1);
  CHECK(f.panels[0].series[1].label == "lr=0.1 (n=1)");

  write(dir / "bad/seed0/evals.csv", "steps,mean_retrun\n5,1\n");
  CHECK_THROWS_WITH(read_learning_curves((dir / "bad").string()),
                    Catch::Contains("evals.csv: no column 'mean_return'") &&
                        Catch::Contains("did you mean 'mean_retrun'"));
  fs::create_directories(dir / "empty");
  CHECK_THROWS_WITH(read_learning_curves((dir / "empty").string()),
                    Catch::Contains("no evals.csv found"));
  CHECK_THROWS_WITH(read_learning_curves((dir / "nope").string()),
                    Catch::Contains("no such directory"));
}

TEST_CASE("trajectory figure: one panel per state and input, units from units.csv or the plant",
          "[unit][plot]") {
  TrajectoryPlotOptions opt;
  opt.units = units_for(kFixtures, "");
  const Figure f =
      trajectory_figure({{kFixtures + "pd.csv", "pd"}, {kFixtures + "zero.csv", "zero"}}, opt);
  REQUIRE(f.panels.size() == 3);  // theta, omega, u: not t, reward or obs:...
  CHECK(f.panels[0].y_label == "theta [rad]");
  CHECK(f.panels[1].y_label == "omega [rad/s]");
  CHECK(f.panels[2].y_label == "u [N m]");
  CHECK(f.panels[2].x_label == "t [s]");
  REQUIRE(f.panels[0].series.size() == 2);
  CHECK(f.panels[0].series[1].label == "zero");
  CHECK(f.panels[0].series[0].x.size() == 61);        // 60 steps: 61 rows
  CHECK(std::isnan(f.panels[2].series[0].y.back()));  // no input after the last state

  // Without units.csv the plant registry gives them, for the states and inputs only.
  const UnitTable plant =
      scenario_units(std::string(RLX_SOURCE_DIR) + "/scenarios/pendulum/swingup.yaml");
  CHECK(plant.at("theta") == "rad");
  CHECK(plant.at("t") == "s");
  CHECK(plant.count("reward") == 0);
  CHECK(units_for("/nonexistent-dir", "").empty());

  opt.vars = {"omega", "reward"};
  const Figure g = trajectory_figure({{kFixtures + "pd.csv", "pd"}}, opt);
  REQUIRE(g.panels.size() == 2);
  CHECK(g.panels[1].y_label == "reward");  // units.csv gives reward no unit
  opt.vars = {"omgea"};
  CHECK_THROWS_WITH(
      trajectory_figure({{kFixtures + "pd.csv", "pd"}}, opt),
      Catch::Contains("pd.csv: no column 'omgea'") && Catch::Contains("did you mean 'omega'"));
}

TEST_CASE("palette slots follow the names in alphabetical order, not their order", "[unit][plot]") {
  CHECK(palette_slots({"lqr", "seed0"}) == std::vector<int>{0, 1});
  CHECK(palette_slots({"seed0", "lqr"}) == std::vector<int>{1, 0});
  CHECK(palette_slots({"zero", "pd", "zero"}) == std::vector<int>{1, 0, 1});
  CHECK(palette_slots({}).empty());

  // A trajectory's lines keep their policy's slot in every panel, whatever the file order.
  TrajectoryPlotOptions opt;
  const Figure ab =
      trajectory_figure({{kFixtures + "pd.csv", "pd"}, {kFixtures + "zero.csv", "zero"}}, opt);
  const Figure ba =
      trajectory_figure({{kFixtures + "zero.csv", "zero"}, {kFixtures + "pd.csv", "pd"}}, opt);
  REQUIRE(ab.panels.size() == ba.panels.size());
  for (std::size_t i = 0; i < ab.panels.size(); ++i) {
    REQUIRE(ab.panels[i].series.size() == 2);
    REQUIRE(ba.panels[i].series.size() == 2);
    CHECK(ab.panels[i].series[0].label == "pd");
    CHECK(ab.panels[i].series[0].slot == 0);
    CHECK(ab.panels[i].series[1].slot == 1);
    CHECK(ba.panels[i].series[0].label == "zero");
    CHECK(ba.panels[i].series[0].slot == 1);
    CHECK(ba.panels[i].series[1].slot == 0);
  }
}

namespace {

// The stroke colour of every data line (a <polyline> of more than two points) of a PLplot
// SVG, by its points.
std::map<std::string, std::string> line_colours(const std::string& svg) {
  std::map<std::string, std::string> out;
  const std::regex line_re("<polyline[^>]*stroke=\"(#[0-9A-F]{6})\"[^>]*points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), line_re);
       it != std::sregex_iterator(); ++it) {
    const std::string points = (*it)[2];
    if (std::count(points.begin(), points.end(), ',') > 2) out[points] = (*it)[1];
  }
  return out;
}

}  // namespace

TEST_CASE("rlx plot trajectory colours each policy by name, as the report does", "[cli][plot]") {
  test::TempDir dir("palette");
  std::string out;
  const std::string pd = kFixtures + "pd.csv", zero = kFixtures + "zero.csv";
  REQUIRE(test::run_rlx("plot trajectory " + zero + " " + pd + " --vars theta --out " +
                            (dir / "zero_pd.svg").string(),
                        out) == 0);
  REQUIRE(test::run_rlx("plot trajectory " + pd + " " + zero + " --vars theta --out " +
                            (dir / "pd_zero.svg").string(),
                        out) == 0);
  const auto a = line_colours(test::read_file((dir / "zero_pd.svg").string()));
  const auto b = line_colours(test::read_file((dir / "pd_zero.svg").string()));
  // The same data line (the same points: the axes do not depend on the order) has the same
  // colour in both; the two policies have two colours, the palette's first two.
  std::set<std::string> colours;
  int common = 0;
  for (const auto& [points, colour] : a) {
    const auto it = b.find(points);
    if (it == b.end()) continue;
    ++common;
    CHECK(it->second == colour);
    colours.insert(colour);
  }
  CHECK(common == 2);
  CHECK(colours == std::set<std::string>{"#0072B2", "#D55E00"});
  // The report lists a simulate directory's files alphabetically: pd first, as slot 0 here.
  const Figure f =
      trajectory_figure({{zero, "zero"}, {pd, "pd"}}, TrajectoryPlotOptions{{"theta"}, {}, ""});
  CHECK(f.panels.at(0).series.at(1).slot == 0);
}

TEST_CASE("table dot chart: mean and ci95 per setting; an unknown metric names the nearest",
          "[unit][plot]") {
  const CsvTable t = parse_csv(
      "learner.lr,trials,failed,r.mean,r.std,r.ci95,r.n,r.min,r.max\n"
      "0.5,3,0,10,2,4.5,3,8,12\n0.1,3,0,20,1,,1,20,20\n",
      "table.csv");
  CHECK(table_metrics(t) == std::vector<std::string>{"r"});
  const Figure f = table_figure(t, "table.csv", "r", "r");
  REQUIRE(f.panels.size() == 1);
  const PlotPanel& p = f.panels[0];
  CHECK(p.categories == std::vector<std::string>{"lr=0.5 (n=3)", "lr=0.1 (n=1)"});
  REQUIRE(p.series.size() == 1);
  CHECK(p.series[0].y == std::vector<double>{10, 20});
  CHECK(p.series[0].lo[0] == 5.5);
  CHECK(p.series[0].hi[0] == 14.5);
  CHECK(std::isnan(p.series[0].lo[1]));  // n = 1: the point alone
  CHECK_THROWS_WITH(
      table_figure(t, "table.csv", "rr", "x"),
      Catch::Contains("table.csv: unknown metric 'rr'") && Catch::Contains("valid: r"));
}

TEST_CASE("rendering is deterministic and writes real SVG and PNG", "[unit][plot]") {
  TrajectoryPlotOptions opt;
  opt.units = units_for(kFixtures, "");
  opt.title = "a <title> & #hash";
  const Figure f =
      trajectory_figure({{kFixtures + "pd.csv", "pd"}, {kFixtures + "zero.csv", "zero"}}, opt);
  const std::string svg = render_figure(f, PlotFormat::svg);
  CHECK(svg == render_figure(f, PlotFormat::svg));
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(svg.find("<title>") == std::string::npos);  // text is escaped into entities
  const std::string png = render_figure(f, PlotFormat::png);
  CHECK(png == render_figure(f, PlotFormat::png));
  const test::RgbaImage img = test::decode_png(png);
  CHECK(img.width == f.width);
  CHECK(img.height == f.panel_height * 3 + 40);
  CHECK(test::distinct_colours(img) > 20);  // lines in two colours, antialiased text

  // A long legend entry widens the figure instead of squeezing the plot.
  Figure wide = f;
  wide.panels.resize(1);
  wide.panels[0].series[0].label = std::string(60, 'x');
  const test::RgbaImage wide_img = test::decode_png(render_figure(wide, PlotFormat::png));
  CHECK(wide_img.width > f.width);
  CHECK(wide_img.height == f.panel_height + 40);

  CHECK(plot_targets("a/b.svg").size() == 1);
  CHECK(plot_targets("a/b").size() == 2);
  CHECK_THROWS_WITH(plot_targets("b.pdf"), Catch::Contains("valid: .svg, .png"));
}

TEST_CASE("HTML escaping and base64", "[unit][plot]") {
  CHECK(html_escape("<a href=\"x\">&'</a>") == "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
  CHECK(base64_encode("Man") == "TWFu");  // RFC 4648 section 10 vectors
  CHECK(base64_encode("fooba") == "Zm9vYmE=");
  CHECK(base64_encode("foob") == "Zm9vYg==");
  CHECK(base64_encode("") == "");
}
