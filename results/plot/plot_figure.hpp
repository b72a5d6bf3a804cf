#pragma once
// A figure as plain data (panels of series, each optionally with a band or interval), and
// its rendering to SVG or PNG bytes. Building a figure is pure; only render_figure touches
// the plotting library (PLplot), so the plot builders are tested on numbers, not pixels.
#include <string>
#include <vector>

namespace rlx {

struct PlotSeries {
  std::string label;           // legend entry; "" = none
  std::vector<double> x, y;    // a non-finite y breaks the line (e.g. the blank last input)
  std::vector<double> lo, hi;  // empty, or one per point: a shaded band (lines) or error bar
  // Its slot in the palette (the colour, and past the palette's colours a dash pattern);
  // -1: its place in the panel. Trajectories take theirs from the file's name (palette_slots).
  int slot = -1;
};

struct PlotPanel {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  // Non-empty: a dot chart over these categories (series x = 0, 1, ... index them), each
  // point drawn with its [lo, hi] interval; empty: lines against a numeric x.
  std::vector<std::string> categories;
};

struct Figure {
  std::string title;
  std::vector<PlotPanel> panels;  // stacked top to bottom
  // Pixels (SVG: points); grown so the plot area keeps 640 px next to long legend entries
  // or category names.
  int width = 960;
  int panel_height = 420;
};

// A palette slot per name (a policy, a trajectory file): the distinct names in alphabetical
// order take slots 0, 1, 2, ..., and a repeated name its first one, so a name's colour does
// not depend on the order the names come in: `rlx plot trajectory sim/seed0.csv sim/lqr.csv`
// colours lqr and seed0 as the report of that directory does.
std::vector<int> palette_slots(const std::vector<std::string>& names);

enum class PlotFormat { svg, png };

// ".svg" -> svg, ".png" -> png; throws std::invalid_argument naming the path otherwise.
PlotFormat plot_format_of(const std::string& path);

// The figure's bytes: PLplot's native SVG driver (text stays text) or its cairo PNG driver.
// Deterministic: the same figure gives the same bytes (neither driver writes a timestamp).
// Throws std::runtime_error when the figure has no panel or the driver fails.
std::string render_figure(const Figure& figure, PlotFormat format);

}  // namespace rlx
