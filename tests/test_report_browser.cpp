// A report as a browser shows it: headless Chromium loads a tiny train run's report.html,
// a script appended to a copy of the page records every image's decoded size, and the
// screenshot must show a real page. Skipped (passes with a message) without /usr/bin/chromium;
// scripts/install-deps.sh installs it. ctest label: browser.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/cli_helpers.hpp"
#include "tests/png_pixels.hpp"
#include "tests/report_fixture.hpp"

using namespace rlx;
namespace fs = std::filesystem;

namespace {

// RLX_CHROMIUM overrides the path (e.g. to check the skip: RLX_CHROMIUM=/nonexistent).
std::string chromium_path() {
  const char* env = std::getenv("RLX_CHROMIUM");
  return env && *env ? env : "/usr/bin/chromium";
}

// After the load event: "<id>=<naturalWidth>x<naturalHeight>" per image and the number of
// data tables, into <p id="rlx-check">, which --dump-dom then shows.
const char* const kCheckScript = R"(<script>
window.addEventListener("load", function () {
  var parts = [];
  for (const img of document.images)
    parts.push(img.id + "=" + (img.complete ? img.naturalWidth + "x" + img.naturalHeight : "0x0"));
  parts.push("tables=" + document.querySelectorAll("table.data").length);
  var p = document.createElement("p");
  p.id = "rlx-check";
  p.textContent = parts.join(" ");
  document.body.appendChild(p);
});
</script>
)";

// After the load event: the viewport's and the page's width, and per data table
// "<id>=<table right>,<box right>,<box scrolls>,<box scrollWidth>" (its box: the element
// that holds it), into <p id="rlx-check">.
const char* const kWidthScript = R"(<script>
window.addEventListener("load", function () {
  var root = document.documentElement;
  var parts = ["viewport=" + root.clientWidth, "page=" + root.scrollWidth];
  for (const t of document.querySelectorAll("table.data")) {
    var box = t.parentElement, x = getComputedStyle(box).overflowX;
    parts.push(t.id + "=" + Math.ceil(t.getBoundingClientRect().right) + "," +
               Math.ceil(box.getBoundingClientRect().right) + "," +
               (x == "auto" || x == "scroll" ? 1 : 0) + "," + box.scrollWidth);
  }
  var p = document.createElement("p");
  p.id = "rlx-check";
  p.textContent = parts.join(" ");
  document.body.appendChild(p);
});
</script>
)";

// Runs Chromium headless with its own profile directory (tests may run in parallel) and
// `what` (--dump-dom or --screenshot=...) on `page` in a window of `size` pixels; stdout to
// `stdout_file`.
int chromium(const test::TempDir& dir, const std::string& what, const fs::path& page,
             const fs::path& stdout_file, const std::string& size = "1200,2400") {
  const std::string cmd = chromium_path() +
                          " --headless --disable-gpu --no-sandbox --hide-scrollbars "
                          "--user-data-dir=" +
                          (dir / "profile").string() + " --window-size=" + size +
                          " --virtual-time-budget=10000 " + what + " file://" + page.string() +
                          " >" + stdout_file.string() + " 2>/dev/null";
  return std::system(cmd.c_str());
}

// `html` with `script` before </body>, written to DIR/checked.html; Chromium's --dump-dom of
// it, and the text of the <p id="rlx-check"> the script added.
std::string checked_dom(const test::TempDir& dir, const std::string& html, const char* script,
                        const std::string& size = "1200,2400") {
  std::string checked = html;
  checked.insert(checked.rfind("</body>"), script);
  const fs::path page = dir / "checked.html";
  std::ofstream(page) << checked;
  REQUIRE(chromium(dir, "--dump-dom", page, dir / "dom.html", size) == 0);
  const std::string dom = test::read_file((dir / "dom.html").string());
  std::smatch m;
  REQUIRE(std::regex_search(dom, m, std::regex("<p id=\"rlx-check\">([^<]*)</p>")));
  return m[1];
}

}  // namespace

TEST_CASE("report.html opens in headless Chromium with every plot decoded and every table",
          "[browser]") {
  if (!fs::exists(chromium_path())) {
    WARN("skipped: " << chromium_path()
                     << " not found (scripts/install-deps.sh installs chromium)");
    SUCCEED();
    return;
  }
  test::TempDir dir("browser");
  const std::string run = (dir / "run").string();
  test::make_tiny_train_run(run);
  std::string out;
  REQUIRE(test::run_rlx("report " + run, out) == 0);
  const std::string html = test::read_file(run + "/report.html");

  // The page's own images and tables, to compare with what the browser shows.
  std::vector<std::string> img_ids;
  const std::regex img_re("<img class=\"plot\" id=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img_re);
       it != std::sregex_iterator(); ++it)
    img_ids.push_back((*it)[1]);
  REQUIRE(img_ids ==
          std::vector<std::string>{"plot-curves", "plot-updates", "plot-trajectories-sim"});
  std::size_t tables = 0;
  for (std::size_t at = 0; (at = html.find("<table class=\"data\"", at)) != std::string::npos; ++at)
    ++tables;
  CHECK(tables >= 6);  // seeds, metrics, and per seed its summary and evals

  std::string checked = html;
  checked.insert(checked.rfind("</body>"), kCheckScript);
  const fs::path page = dir / "checked.html";
  std::ofstream(page) << checked;

  REQUIRE(chromium(dir, "--dump-dom", page, dir / "dom.html") == 0);
  const std::string dom = test::read_file((dir / "dom.html").string());
  std::smatch m;
  REQUIRE(std::regex_search(dom, m, std::regex("<p id=\"rlx-check\">([^<]*)</p>")));
  const std::string report = m[1];
  INFO("browser saw: " << report);
  // PLplot figures are 960 px wide; heights: one panel of 420 + 40, three of 300 + 40.
  CHECK_THAT(report, Catch::Contains("plot-curves=960x460"));
  CHECK_THAT(report, Catch::Contains("plot-trajectories-sim=960x940"));
  CHECK_THAT(report, Catch::Contains("plot-updates=960x"));  // 260 px per learner quantity
  CHECK_THAT(report, Catch::Contains("tables=" + std::to_string(tables)));
  for (const char* id : {"id=\"results\"", "id=\"curves\"", "id=\"updates\"", "id=\"simulate-sim\"",
                         "id=\"scenario\"", "id=\"seeds\"", "id=\"details-seed1\""})
    CHECK_THAT(dom, Catch::Contains(id));

  REQUIRE(chromium(dir, "--screenshot=" + (dir / "shot.png").string(), page, dir / "log.txt") == 0);
  const test::RgbaImage shot = test::decode_png(test::read_file((dir / "shot.png").string()));
  CHECK(shot.width == 1200);
  CHECK(shot.height == 2400);
  // A blank or failed page has a handful of colours; text, plots and bands have hundreds.
  CHECK(test::distinct_colours(shot) > 200);
  // The first two series colours of the plots (Okabe-Ito blue and vermillion; the page's
  // own style uses neither): the learning curve and the trajectories are on the screen.
  CHECK(test::count_colour(shot, 0x0072B2) > 500);
  CHECK(test::count_colour(shot, 0xD55E00) > 500);
}

TEST_CASE("report.html at 1,280 px: no table is cut, a wide one scrolls in its box", "[browser]") {
  if (!fs::exists(chromium_path())) {
    WARN("skipped: " << chromium_path()
                     << " not found (scripts/install-deps.sh installs chromium)");
    SUCCEED();
    return;
  }
  test::TempDir dir("browser_width");
  const std::string run = (dir / "run").string();
  test::make_tiny_train_run(run);
  // The crane's control metrics: 18 columns, wider than a 1,280 px window.
  std::string out;
  REQUIRE(test::run_rlx("simulate " + std::string(RLX_SOURCE_DIR) +
                            "/scenarios/crane/policy_a.yaml --policy grasp --policy zero "
                            "--steps 20 --out " +
                            run + "/crane",
                        out) == 0);
  REQUIRE(test::run_rlx("report " + run, out) == 0);
  const std::string report =
      checked_dom(dir, test::read_file(run + "/report.html"), kWidthScript, "1280,1600");
  INFO("browser saw: " << report);
  std::smatch m;
  REQUIRE(std::regex_search(report, m, std::regex("viewport=(\\d+) page=(\\d+)")));
  const int viewport = std::stoi(m[1]), page = std::stoi(m[2]);
  CHECK(viewport == 1280);
  CHECK(page <= viewport);  // nothing makes the page wider than the window
  int tables = 0;
  bool wide_seen = false;
  const std::regex table_re("([a-z0-9-]+)=(\\d+),(\\d+),([01]),(\\d+)");
  for (auto it = std::sregex_iterator(report.begin(), report.end(), table_re);
       it != std::sregex_iterator(); ++it) {
    const std::string id = (*it)[1];
    const int right = std::stoi((*it)[2]), box_right = std::stoi((*it)[3]);
    const bool scrolls = (*it)[4] == "1";
    INFO("table " << id);
    ++tables;
    CHECK(box_right <= viewport);
    // A table wider than its box is reachable by scrolling the box, not cut off.
    if (right > box_right) CHECK(scrolls);
    if (id == "table-metrics-crane") {
      wide_seen = true;
      CHECK(right > viewport);  // the case this test is about: wider than the window
      CHECK(std::stoi((*it)[5]) >= right - box_right);
    }
  }
  CHECK(tables >= 6);
  CHECK(wide_seen);
}
