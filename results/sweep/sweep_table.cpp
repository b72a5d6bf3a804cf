#include "results/sweep/sweep_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "core/random/rng.hpp"
#include "results/table/csv.hpp"
#include "results/table/statistics.hpp"

namespace rlx {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr long kNoBaseline = -1;

// One metric of one setting; NaN marks an undefined number (written as an empty cell).
struct MetricCell {
  std::size_t n = 0;
  double mean = kNaN, sd = kNaN, ci95 = kNaN, min = kNaN, max = kNaN;
  double diff = kNaN, lo = kNaN, hi = kNaN;  // versus the baseline setting
  std::string vs;                            // "", "baseline", "higher", "lower" or "tie"
};

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
  return out;
}

// "k1=v1, k2=v2" for the keys and values given, in the order given.
std::string describe(const std::vector<std::string>& keys, const std::vector<std::string>& vals) {
  std::vector<std::string> parts;
  for (std::size_t k = 0; k < keys.size(); ++k) parts.push_back(keys[k] + "=" + vals[k]);
  return join(parts);
}

std::size_t key_index(const SweepTableInput& in, const std::string& name, const char* field) {
  const auto it = std::find(in.keys.begin(), in.keys.end(), name);
  if (it == in.keys.end())
    throw std::invalid_argument(fmt::format("{}: '{}' is not a varied key; the varied keys are: {}",
                                            field, name, join(in.keys)));
  return static_cast<std::size_t>(it - in.keys.begin());
}

void check_shapes(const SweepTableInput& in) {
  const std::size_t s = in.settings.size();
  if (in.values.size() != s || in.trials.size() != s || in.failed.size() != s)
    throw std::invalid_argument(fmt::format(
        "sweep table: {} settings but {} value lists, {} trial counts, {} failure counts", s,
        in.values.size(), in.trials.size(), in.failed.size()));
  for (std::size_t i = 0; i < s; ++i) {
    if (in.settings[i].size() != in.keys.size())
      throw std::invalid_argument(fmt::format("sweep table: setting {} has {} values for {} keys",
                                              i, in.settings[i].size(), in.keys.size()));
    if (in.values[i].size() != in.metrics.size())
      throw std::invalid_argument(fmt::format("sweep table: setting {} has {} metrics, expected {}",
                                              i, in.values[i].size(), in.metrics.size()));
  }
}

// Column order: the `rows` keys (all keys when empty), then the remaining keys in grid order.
std::vector<std::size_t> key_order(const SweepTableInput& in) {
  std::vector<std::size_t> order;
  for (const auto& name : in.rows) {
    const std::size_t k = key_index(in, name, "table.rows");
    if (std::find(order.begin(), order.end(), k) != order.end())
      throw std::invalid_argument("table.rows: '" + name + "' is listed twice");
    order.push_back(k);
  }
  for (std::size_t k = 0; k < in.keys.size(); ++k)
    if (std::find(order.begin(), order.end(), k) == order.end()) order.push_back(k);
  return order;
}

// Settings sorted by the tuple of value indices along `keys` (a value's index is the order in
// which its text first appears in `settings`, i.e. the grid's own order, not lexical order).
std::vector<std::size_t> row_order(const SweepTableInput& in,
                                   const std::vector<std::size_t>& keys) {
  std::vector<std::map<std::string, std::size_t>> first_seen(in.keys.size());
  for (const auto& setting : in.settings)
    for (std::size_t k = 0; k < in.keys.size(); ++k)
      first_seen[k].emplace(setting[k], first_seen[k].size());  // keeps the first index
  std::vector<std::vector<std::size_t>> rank(in.settings.size());
  for (std::size_t s = 0; s < in.settings.size(); ++s)
    for (std::size_t k : keys) rank[s].push_back(first_seen[k].at(in.settings[s][k]));
  std::vector<std::size_t> order(in.settings.size());
  for (std::size_t s = 0; s < order.size(); ++s) order[s] = s;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return rank[a] < rank[b]; });
  return order;
}

// Per setting, the index of its baseline setting: its own values with the baseline's values
// substituted on the baseline keys. kNoBaseline for every setting when no baseline is given.
std::vector<long> baselines(const SweepTableInput& in) {
  std::vector<long> base(in.settings.size(), kNoBaseline);
  if (in.baseline.empty()) return base;
  std::vector<std::pair<std::size_t, std::string>> fixed;
  std::vector<std::string> names, vals;
  for (const auto& [name, value] : in.baseline) {
    const std::size_t k = key_index(in, name, "table.baseline");
    for (const auto& f : fixed)
      if (f.first == k)
        throw std::invalid_argument("table.baseline: '" + name + "' is given twice");
    fixed.emplace_back(k, value);
    names.push_back(name);
    vals.push_back(value);
  }
  for (std::size_t s = 0; s < in.settings.size(); ++s) {
    std::vector<std::string> want = in.settings[s];
    for (const auto& [k, value] : fixed) want[k] = value;
    const auto it = std::find(in.settings.begin(), in.settings.end(), want);
    if (it == in.settings.end())
      throw std::invalid_argument(fmt::format(
          "table.baseline {}: no setting has {} (the baseline of {})", describe(names, vals),
          describe(in.keys, want), describe(in.keys, in.settings[s])));
    base[s] = it - in.settings.begin();
  }
  return base;
}

// The index of the metric table.best picks by; throws when it is not a metric of the table.
long best_metric(const SweepTableInput& in) {
  if (in.best_by.empty()) return -1;
  const auto it = std::find(in.metrics.begin(), in.metrics.end(), in.best_by);
  if (it == in.metrics.end())
    throw std::invalid_argument(fmt::format(
        "table.best.by: '{}' is not a metric; the metrics are: {}", in.best_by, join(in.metrics)));
  if (in.trial_values.size() != in.settings.size() || in.trial_seeds.size() != in.settings.size())
    throw std::invalid_argument("sweep table: table.best needs the trials of every setting");
  return it - in.metrics.begin();
}

// Setting s's best trial by metric m: the highest value (the lowest with best_lowest), the
// first in seed order on a tie; trials where the metric is undefined are not candidates.
// -1 when no trial has it.
long best_trial(const SweepTableInput& in, std::size_t s, std::size_t m) {
  long best = -1;
  const auto& rows = in.trial_values[s];
  for (std::size_t t = 0; t < rows.size(); ++t) {
    const double v = rows[t].at(m);
    if (std::isnan(v)) continue;
    const double b = best < 0 ? kNaN : rows[static_cast<std::size_t>(best)][m];
    if (best < 0 || (in.best_lowest ? v < b : v > b)) best = static_cast<long>(t);
  }
  return best;
}

MetricCell metric_cell(const SweepTableInput& in, std::size_t s, std::size_t m, long base) {
  const std::vector<double>& v = in.values[s][m];
  MetricCell c;
  c.n = v.size();
  if (!v.empty()) {
    c.mean = mean_of(v);
    c.min = *std::min_element(v.begin(), v.end());
    c.max = *std::max_element(v.begin(), v.end());
  }
  if (v.size() >= 2) {
    c.sd = sample_std(v);
    c.ci95 = ci95_half_width(v);
  }
  if (base == kNoBaseline) return c;
  if (static_cast<std::size_t>(base) == s) {
    c.vs = "baseline";
    return c;
  }
  const std::vector<double>& b = in.values[static_cast<std::size_t>(base)][m];
  if (!v.empty() && !b.empty()) c.diff = c.mean - mean_of(b);
  if (v.size() >= 2 && b.size() >= 2) {
    // One seed per (setting, metric), so a cell does not depend on the other settings.
    const std::uint64_t seed = Rng::derive_seed(Rng::derive_seed(in.bootstrap_seed, s), m);
    const Interval iv = bootstrap_mean_diff_ci95(v, b, seed, in.bootstrap_resamples);
    c.lo = iv.lo;
    c.hi = iv.hi;
    c.vs = iv.lo > 0.0 ? "higher" : iv.hi < 0.0 ? "lower" : "tie";
  }
  return c;
}

void add_number(CsvWriter& w, double v) {
  if (std::isnan(v))
    w.add(std::string());
  else
    w.add(v);
}

// A markdown table cell: '|' would end the cell and a newline the row.
std::string md_cell(const std::string& v) {
  std::string out;
  for (char c : v)
    out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

std::string md_mean(const MetricCell& c) {
  if (c.n == 0 || std::isnan(c.mean)) return "-";
  if (std::isnan(c.ci95)) return fmt::format("{:.4g}", c.mean);
  return fmt::format("{:.4g} ± {:.4g}", c.mean, c.ci95);
}

std::string md_vs(const MetricCell& c) {
  if (c.vs == "baseline") return c.vs;
  if (std::isnan(c.diff)) return "-";
  if (std::isnan(c.lo)) return fmt::format("{:+.3g}", c.diff);
  return fmt::format("{:+.3g} [{:.3g}, {:.3g}]{}", c.diff, c.lo, c.hi,
                     c.vs == "higher" || c.vs == "lower" ? " *" : "");
}

std::string md_row(const std::vector<std::string>& cells) {
  std::string out = "|";
  // Appended piece by piece: `" " + string` trips GCC 12's false -Wrestrict (GCC bug 105329).
  for (const auto& c : cells) out.append(" ").append(md_cell(c)).append(" |");
  return out + "\n";
}

}  // namespace

SweepTables build_sweep_tables(const SweepTableInput& in) {
  check_shapes(in);
  const std::vector<std::size_t> keys = key_order(in);
  const std::vector<long> base = baselines(in);
  const bool with_baseline = !in.baseline.empty();
  const long best_m = best_metric(in);

  std::vector<std::string> header, md_header;
  for (std::size_t k : keys) header.push_back(in.keys[k]);
  md_header = header;
  md_header.push_back("n");
  header.insert(header.end(), {"trials", "failed"});
  if (best_m >= 0) {
    header.push_back("best.seed");
    md_header.push_back("best seed");
  }
  for (const auto& m : in.metrics) {
    for (const char* col : {"mean", "std", "ci95", "n", "min", "max"})
      header.push_back(m + "." + col);
    if (best_m >= 0) header.push_back(m + ".best");
    if (with_baseline)
      for (const char* col : {"diff", "diff_lo", "diff_hi", "vs_baseline"})
        header.push_back(m + "." + col);
    md_header.push_back(m);
    if (best_m >= 0) md_header.push_back(m + " (best)");
  }
  if (with_baseline)
    for (const auto& m : in.metrics) md_header.push_back(m + " vs baseline");

  CsvWriter csv(header);
  std::string md = "# " + in.title + "\n\n" + md_row(md_header) + "|";
  for (std::size_t i = 0; i < md_header.size(); ++i) md += i < keys.size() ? " --- |" : " ---: |";
  md += "\n";

  for (std::size_t s : row_order(in, keys)) {
    std::vector<std::string> md_cells;
    for (std::size_t k : keys) {
      csv.add(in.settings[s][k]);
      md_cells.push_back(in.settings[s][k]);
    }
    csv.add(static_cast<long>(in.trials[s])).add(static_cast<long>(in.failed[s]));
    const int ok = in.trials[s] - in.failed[s];
    md_cells.push_back(in.failed[s] > 0 ? fmt::format("{} ({} failed)", ok, in.failed[s])
                                        : fmt::format("{}", ok));
    const long best = best_m >= 0 ? best_trial(in, s, static_cast<std::size_t>(best_m)) : -1;
    if (best_m >= 0) {
      const std::string seed =
          best >= 0 ? std::to_string(in.trial_seeds[s].at(static_cast<std::size_t>(best))) : "";
      csv.add(seed);
      md_cells.push_back(best >= 0 ? seed : "-");
    }
    std::vector<std::string> md_vs_cells;
    for (std::size_t m = 0; m < in.metrics.size(); ++m) {
      const MetricCell c = metric_cell(in, s, m, base[s]);
      add_number(csv, c.mean);
      add_number(csv, c.sd);
      add_number(csv, c.ci95);
      csv.add(static_cast<long>(c.n));
      add_number(csv, c.min);
      add_number(csv, c.max);
      const double best_v =
          best >= 0 ? in.trial_values[s][static_cast<std::size_t>(best)].at(m) : kNaN;
      if (best_m >= 0) add_number(csv, best_v);
      if (with_baseline) {
        add_number(csv, c.diff);
        add_number(csv, c.lo);
        add_number(csv, c.hi);
        csv.add(c.vs);
      }
      md_cells.push_back(md_mean(c));
      if (best_m >= 0) md_cells.push_back(std::isnan(best_v) ? "-" : fmt::format("{:.4g}", best_v));
      md_vs_cells.push_back(md_vs(c));
    }
    if (with_baseline) md_cells.insert(md_cells.end(), md_vs_cells.begin(), md_vs_cells.end());
    csv.end_row();
    md += md_row(md_cells);
  }

  md += "\nmean ± half-width of the 95 % Student-t confidence interval over seeds";
  if (best_m >= 0)
    md += fmt::format("; (best): the value of the trial with the {} {} (best seed)",
                      in.best_lowest ? "lowest" : "highest", md_cell(in.best_by));
  if (with_baseline) {
    std::vector<std::string> names, vals;
    for (const auto& [k, v] : in.baseline) {
      names.push_back(k);
      vals.push_back(v);
    }
    md += fmt::format(
        "; vs baseline ({}): difference of means [bootstrap 95 % interval, {} resamples of the "
        "seeds]; * = the interval excludes 0",
        md_cell(describe(names, vals)), in.bootstrap_resamples);
  }
  md += ".\n";
  return {csv.text(), md};
}

}  // namespace rlx
