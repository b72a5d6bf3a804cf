// render_figure with PLplot: the only file that includes the plotting library.
#include <plplot/plplot.h>
#include <stdio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "results/plot/plot_figure.hpp"

namespace rlx {
namespace {

// PLplot keeps its streams in library-wide tables and is not thread-safe; one figure at a
// time is drawn (rlx draws from one thread, the lock only makes that explicit).
std::mutex& plplot_mutex() {
  static std::mutex m;
  return m;
}

// Colour map 0: index 0 the background, 1 axes and text, then the Okabe-Ito palette (readable
// for the common colour-vision deficiencies; yellow left out, it vanishes on white).
struct Rgb {
  int r, g, b;
};
constexpr Rgb kSeriesColours[] = {{0, 114, 178}, {213, 94, 0},   {0, 158, 115}, {204, 121, 167},
                                  {230, 159, 0}, {86, 180, 233}, {0, 0, 0},     {128, 128, 128}};
constexpr int kColourCount = static_cast<int>(std::size(kSeriesColours));
constexpr int kFirstLine = 2;                          // cmap0 index of series i: 2 + i mod n
constexpr int kFirstBand = kFirstLine + kColourCount;  // the same colours, translucent
constexpr int kGrid = kFirstBand + kColourCount;       // light grey grid lines
constexpr int kForeground = 1;                         // cmap0 index 0 is the background (plscolbg)

int line_colour(std::size_t i) { return kFirstLine + static_cast<int>(i % kColourCount); }
// Past the palette, series k also gets PLplot's dash pattern 1 + k / 8 (8 patterns), so up
// to 64 series stay distinguishable.
int line_style(std::size_t i) { return 1 + static_cast<int>((i / kColourCount) % 8); }
int band_colour(std::size_t i) { return kFirstBand + static_cast<int>(i % kColourCount); }
// The palette slot of series k of a panel: its own, or its place.
std::size_t slot_of(const PlotPanel& p, std::size_t k) {
  return p.series[k].slot >= 0 ? static_cast<std::size_t>(p.series[k].slot) : k;
}

// '#' starts a PLplot text escape (#gm = Greek mu); written text must not trigger one.
std::string plplot_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    out += c;
    if (c == '#') out += '#';
  }
  return out;
}

bool finite(double v) { return std::isfinite(v); }

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!finite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // Padded by 5 % each side so lines do not run along the frame; a flat or empty range gets
  // a unit width.
  Range padded(double pad = 0.05) const {
    if (!(lo <= hi)) return {0.0, 1.0};
    if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) return {lo - 1.0, hi + 1.0};
    const double d = (hi - lo) * pad;
    return {lo - d, hi + d};
  }
};

// Runs of consecutive indices whose x, y (and band, when asked) are finite.
std::vector<std::pair<std::size_t, std::size_t>> finite_runs(const PlotSeries& s, bool band) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  std::size_t start = 0;
  bool open = false;
  const std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t i = 0; i <= n; ++i) {
    const bool ok = i < n && finite(s.x[i]) && finite(s.y[i]) &&
                    (!band || (finite(s.lo[i]) && finite(s.hi[i])));
    if (ok && !open) start = i, open = true;
    if (!ok && open) runs.emplace_back(start, i), open = false;
  }
  return runs;
}

bool has_band(const PlotSeries& s) {
  return s.lo.size() == s.y.size() && s.hi.size() == s.y.size() && !s.y.empty();
}

std::size_t longest_label(const PlotPanel& p) {
  std::size_t n = 0;
  for (const auto& s : p.series) n = std::max(n, s.label.size());
  return n;
}

// The legend in the panel's right margin (so it never covers data): one row per labelled
// series from the top, a line sample (a dot for dot charts) and the label. Rows shrink, text
// with them, when there are more than the margin's height holds at 24 px each.
struct Box {
  double x0, x1, y0, y1;  // normalised device coordinates
  double width_px, height_px;
};
void draw_legend(const PlotPanel& p, const Box& box, double text_scale) {
  std::vector<std::size_t> entries;
  for (std::size_t i = 0; i < p.series.size(); ++i)
    if (!p.series[i].label.empty()) entries.push_back(i);
  if (entries.empty()) return;
  plvpor(box.x0, box.x1, box.y0, box.y1);
  plwind(0.0, 1.0, 0.0, 1.0);
  const double row_px = std::min(24.0, box.height_px / static_cast<double>(entries.size()));
  plschr(0.0, text_scale * 0.9 * std::min(1.0, row_px / 24.0));
  const double row = row_px / box.height_px, sample = 36.0 / box.width_px;
  for (std::size_t j = 0; j < entries.size(); ++j) {
    const std::size_t k = entries[j];
    PLFLT y = 1.0 - (static_cast<double>(j) + 0.5) * row;
    plcol0(line_colour(slot_of(p, k)));
    plwidth(2.0);
    if (p.categories.empty()) {
      pllsty(line_style(slot_of(p, k)));
      PLFLT xs[2] = {0.0, sample}, ys[2] = {y, y};
      plline(2, xs, ys);
      pllsty(1);
    } else {
      PLFLT x = 0.5 * sample;
      plpoin(1, &x, &y, 17);
    }
    plwidth(1.0);
    plcol0(kForeground);
    plptex(sample + 8.0 / box.width_px, y, 1.0, 0.0, 0.0, plplot_text(p.series[k].label).c_str());
  }
  plschr(0.0, text_scale);
}

void draw_lines(const PlotPanel& p) {
  Range xr, yr;
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < s.y.size() && i < s.x.size(); ++i) {
      if (!finite(s.y[i])) continue;
      xr.add(s.x[i]);
      yr.add(s.y[i]);
      if (has_band(s)) yr.add(s.lo[i]), yr.add(s.hi[i]);
    }
  const Range x = xr.lo <= xr.hi && xr.hi > xr.lo ? xr : xr.padded();
  const Range y = yr.padded();
  plwind(x.lo, x.hi, y.lo, y.hi);
  plcol0(kGrid);  // grid first, under the data
  plbox("g", 0.0, 0, "g", 0.0, 0);
  // Bands first, so every line is drawn over every band.
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const auto& s = p.series[k];
    if (!has_band(s)) continue;
    plcol0(band_colour(slot_of(p, k)));
    for (auto [a, b] : finite_runs(s, true)) {
      std::vector<PLFLT> px, py;
      for (std::size_t i = a; i < b; ++i) px.push_back(s.x[i]), py.push_back(s.lo[i]);
      for (std::size_t i = b; i-- > a;) px.push_back(s.x[i]), py.push_back(s.hi[i]);
      if (px.size() >= 3) plfill(static_cast<PLINT>(px.size()), px.data(), py.data());
    }
  }
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const auto& s = p.series[k];
    plcol0(line_colour(slot_of(p, k)));
    pllsty(line_style(slot_of(p, k)));
    plwidth(2.0);
    for (auto [a, b] : finite_runs(s, false)) {
      const auto n = static_cast<PLINT>(b - a);
      if (n >= 2)
        plline(n, s.x.data() + a, s.y.data() + a);
      else
        plpoin(n, s.x.data() + a, s.y.data() + a, 17);
    }
    plwidth(1.0);
    pllsty(1);
  }
  plcol0(kForeground);
  plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
}

// A horizontal dot chart (Cleveland): one row per category, the value on the x axis with
// its interval as an error bar; several series are offset slightly within a row.
void draw_dots(const PlotPanel& p) {
  Range vr;
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      vr.add(s.y[i]);
      if (has_band(s)) vr.add(s.lo[i]), vr.add(s.hi[i]);
    }
  const Range v = vr.padded();
  const auto rows = static_cast<double>(p.categories.size());
  plwind(v.lo, v.hi, rows - 0.5, -0.5);  // first category on top
  plcol0(kGrid);
  plbox("g", 0.0, 0, "", 0.0, 0);
  const double spread = p.series.size() > 1 ? 0.5 / static_cast<double>(p.series.size()) : 0.0;
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const auto& s = p.series[k];
    plcol0(line_colour(slot_of(p, k)));
    plwidth(2.0);
    const double offset =
        spread * (static_cast<double>(k) - 0.5 * static_cast<double>(p.series.size() - 1));
    for (std::size_t i = 0; i < s.y.size() && i < s.x.size(); ++i) {
      PLFLT row = s.x[i] + offset, val = s.y[i];
      if (!finite(val)) continue;
      if (has_band(s) && finite(s.lo[i]) && finite(s.hi[i])) {
        PLFLT lo = s.lo[i], hi = s.hi[i];
        plerrx(1, &lo, &hi, &row);
      }
      plssym(0.0, 1.6);
      plpoin(1, &val, &row, 17);
      plssym(0.0, 1.0);
    }
    plwidth(1.0);
  }
  plcol0(kForeground);
  plbox("bcnst", 0.0, 0, "bc", 1.0, 0);
  for (std::size_t i = 0; i < p.categories.size(); ++i) {
    const double pos = 1.0 - (static_cast<double>(i) + 0.5) / rows;  // from the bottom
    plmtex("lv", 0.8, pos, 1.0, plplot_text(p.categories[i]).c_str());
  }
}

// Margins in pixels: room for tick labels and axis labels; a legend column on the right and
// category names on the left when the panel has them.
struct Margins {
  double left, right, top, bottom;
};
Margins margins_of(const PlotPanel& p) {
  std::size_t cat = 0;
  for (const auto& c : p.categories) cat = std::max(cat, c.size());
  const std::size_t legend = longest_label(p);
  // About 10 px per character at the text size draw_figure sets (measured on DejaVu Sans).
  return {p.categories.empty() ? 90.0 : 40.0 + 10.0 * static_cast<double>(cat),
          legend == 0 ? 30.0 : 80.0 + 9.0 * static_cast<double>(legend), 45.0, 65.0};
}

// The figure's width, grown when long legend entries or category names would leave the
// plot area narrower than 640 pixels.
int page_width(const Figure& f) {
  double width = f.width;
  for (const auto& p : f.panels) {
    const Margins m = margins_of(p);
    width = std::max(width, m.left + m.right + 640.0);
  }
  return static_cast<int>(std::ceil(width));
}

void draw_figure(const Figure& f) {
  plspage(0, 0, page_width(f), f.panel_height * static_cast<int>(f.panels.size()) + 40, 0, 0);
  plscmap0n(kGrid + 1);
  plscol0(kGrid, 215, 215, 215);
  plscolbg(255, 255, 255);
  plscol0(kForeground, 0, 0, 0);
  for (int i = 0; i < kColourCount; ++i) {
    const Rgb c = kSeriesColours[i];
    plscol0(kFirstLine + i, c.r, c.g, c.b);
    plscol0a(kFirstBand + i, c.r, c.g, c.b, 0.22);
  }
  plinit();
  pladv(0);
  const double page_w = page_width(f);
  const double page_h = f.panel_height * static_cast<double>(f.panels.size()) + 40.0;
  // PLplot scales its default character height with the mean of the page's width and
  // height; this keeps text the size it has on a 960 x 400 page whatever the figure's size.
  const double text_scale = 680.0 / (0.5 * (page_w + page_h));
  plschr(0.0, text_scale);
  plcol0(kForeground);
  if (!f.title.empty()) {
    plvpor(0.0, 1.0, 0.0, 1.0);
    plschr(0.0, 1.25 * text_scale);
    plmtex("t", -1.6, 0.5, 0.5, plplot_text(f.title).c_str());
    plschr(0.0, text_scale);
  }
  for (std::size_t i = 0; i < f.panels.size(); ++i) {
    const PlotPanel& p = f.panels[i];
    const Margins m = margins_of(p);
    const double top = 40.0 + f.panel_height * static_cast<double>(i);
    const double bottom = top + f.panel_height;
    plvpor(m.left / page_w, 1.0 - m.right / page_w, 1.0 - (bottom - m.bottom) / page_h,
           1.0 - (top + m.top) / page_h);
    if (p.categories.empty())
      draw_lines(p);
    else
      draw_dots(p);
    plcol0(kForeground);
    pllab(plplot_text(p.x_label).c_str(), plplot_text(p.y_label).c_str(),
          plplot_text(p.title).c_str());
    if (i == 0)  // the series are the same files in every panel
      draw_legend(
          p,
          {1.0 - (m.right - 20.0) / page_w, 1.0 - 4.0 / page_w, 1.0 - (bottom - m.bottom) / page_h,
           1.0 - (top + m.top) / page_h, m.right - 24.0, f.panel_height - m.top - m.bottom},
          text_scale);
  }
}

}  // namespace

std::vector<int> palette_slots(const std::vector<std::string>& names) {
  std::vector<std::string> sorted = names;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  std::vector<int> slots;
  for (const auto& n : names)
    slots.push_back(
        static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), n) - sorted.begin()));
  return slots;
}

PlotFormat plot_format_of(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".svg") return PlotFormat::svg;
  if (ext == ".png") return PlotFormat::png;
  throw std::invalid_argument("'" + path + "': cannot tell the image format from '" + ext +
                              "'; valid: .svg, .png (no extension: both)");
}

std::string render_figure(const Figure& figure, PlotFormat format) {
  if (figure.panels.empty()) throw std::runtime_error("a figure needs at least one panel");
  std::lock_guard lock(plplot_mutex());
  // The drivers write to a FILE*; a memory stream keeps the bytes off the disk until the
  // caller writes them atomically. PLplot closes the stream in plend1.
  char* buffer = nullptr;
  std::size_t size = 0;
  FILE* stream = open_memstream(&buffer, &size);
  if (!stream) throw std::runtime_error("cannot open a memory stream for the plot");
  PLINT id = 0;
  plmkstrm(&id);
  plsdev(format == PlotFormat::svg ? "svg" : "pngcairo");
  plsfile(stream);
  draw_figure(figure);
  plend1();  // flushes the page and fcloses `stream`
  std::unique_ptr<char, decltype(&free)> owned(buffer, &free);
  if (size == 0) throw std::runtime_error("the plot driver wrote nothing");
  return std::string(buffer, size);
}

}  // namespace rlx
