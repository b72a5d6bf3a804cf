#include "results/sweep/sweep_outputs.hpp"

#include <cstdlib>
#include <limits>
#include <map>
#include <stdexcept>

#include "core/io/atomic_file.hpp"
#include "results/sweep/sweep_table.hpp"
#include "results/table/csv.hpp"

namespace rlx {
namespace {

std::vector<std::string> header(const SweepManifest& m, bool time) {
  std::vector<std::string> h = {"trial"};
  h.insert(h.end(), m.keys.begin(), m.keys.end());
  h.push_back("seed");
  for (const auto& x : m.metrics)
    if (x.time == time) h.push_back(x.name);
  h.push_back(time ? "wall_s" : "status");
  return h;
}

void add_value(CsvWriter& csv, const std::optional<double>& v) {
  v ? csv.add(*v) : csv.add(std::string());
}

}  // namespace

SweepFiles sweep_files(const SweepManifest& m, const std::vector<TrialResult>& results) {
  SweepFiles f;
  CsvWriter res(header(m, false)), tim(header(m, true));
  SweepTableInput t;
  t.title = m.name;
  t.keys = m.keys;
  t.settings = m.settings;
  for (const auto& x : m.metrics) t.metrics.push_back(x.name);
  t.rows = m.table_rows;
  t.baseline = m.baseline;
  t.best_by = m.best_by;
  t.best_lowest = m.best_lowest;
  t.trial_seeds.assign(m.settings.size(), {});
  t.trial_values.assign(m.settings.size(), {});
  t.values.assign(m.settings.size(), std::vector<std::vector<double>>(m.metrics.size()));
  t.trials.assign(m.settings.size(), 0);
  t.failed.assign(m.settings.size(), 0);
  for (const TrialResult& r : results) {
    const std::size_t s = m.setting_of(r.trial);
    for (CsvWriter* csv : {&res, &tim}) {
      csv->add(static_cast<long>(r.trial));
      for (const auto& v : m.settings[s]) csv->add(v);
      csv->add(static_cast<long>(m.seed_of(r.trial)));
    }
    for (std::size_t i = 0; i < m.metrics.size(); ++i)
      add_value(m.metrics[i].time ? tim : res, r.values[i]);
    res.add(r.status);
    tim.add(r.wall_s);
    res.end_row();
    tim.end_row();
    ++t.trials[s];
    if (r.status != "ok") {
      ++t.failed[s];
      continue;
    }
    std::vector<double> row;
    for (std::size_t i = 0; i < m.metrics.size(); ++i) {
      if (r.values[i]) t.values[s][i].push_back(*r.values[i]);
      row.push_back(r.values[i].value_or(std::numeric_limits<double>::quiet_NaN()));
    }
    t.trial_seeds[s].push_back(m.seed_of(r.trial));
    t.trial_values[s].push_back(std::move(row));
  }
  // Settings of which this directory ran nothing (another shard's) stay out of its table.
  SweepTableInput shown = t;
  shown.settings.clear();
  shown.values.clear();
  shown.trials.clear();
  shown.failed.clear();
  shown.trial_seeds.clear();
  shown.trial_values.clear();
  for (std::size_t s = 0; s < t.settings.size(); ++s) {
    if (t.trials[s] == 0) continue;
    shown.trial_seeds.push_back(t.trial_seeds[s]);
    shown.trial_values.push_back(t.trial_values[s]);
    shown.settings.push_back(t.settings[s]);
    shown.values.push_back(t.values[s]);
    shown.trials.push_back(t.trials[s]);
    shown.failed.push_back(t.failed[s]);
  }
  // A shard may lack a setting's baseline; its table then has no comparison.
  try {
    const SweepTables tables = build_sweep_tables(shown);
    f.table_csv = tables.csv;
    f.table_md = tables.md;
  } catch (const std::invalid_argument&) {
    if (m.shard_count == 1 || shown.baseline.empty()) throw;
    shown.baseline.clear();
    const SweepTables tables = build_sweep_tables(shown);
    f.table_csv = tables.csv;
    f.table_md = tables.md;
  }
  f.results_csv = res.text();
  f.timing_csv = tim.text();
  return f;
}

void write_sweep_files(const std::string& dir, const SweepFiles& f) {
  write_file_atomic(dir + "/results.csv", f.results_csv);
  write_file_atomic(dir + "/timing.csv", f.timing_csv);
  write_file_atomic(dir + "/table.csv", f.table_csv);
  write_file_atomic(dir + "/table.md", f.table_md);
}

std::vector<TrialResult> read_sweep_results(const std::string& dir, const SweepManifest& m) {
  const CsvTable res = read_csv_file(dir + "/results.csv");
  const CsvTable tim = read_csv_file(dir + "/timing.csv");
  if (res.header != header(m, false))
    throw std::runtime_error("'" + dir + "/results.csv' does not have the columns of " + dir +
                             "/sweep.json");
  if (tim.header != header(m, true) || tim.rows.size() != res.rows.size())
    throw std::runtime_error("'" + dir + "/timing.csv' does not match its results.csv");
  const auto number = [](const std::string& cell) -> std::optional<double> {
    if (cell.empty()) return std::nullopt;
    return std::strtod(cell.c_str(), nullptr);  // shortest round-trip text: exact
  };
  std::vector<TrialResult> out;
  for (std::size_t row = 0; row < res.rows.size(); ++row) {
    const auto& rr = res.rows[row];
    const auto& tr = tim.rows[row];
    TrialResult r;
    r.trial = std::strtoul(rr[0].c_str(), nullptr, 10);
    if (r.trial >= m.trial_count() || tr[0] != rr[0])
      throw std::runtime_error("'" + dir + "/results.csv' row " + std::to_string(row + 2) +
                               ": trial " + rr[0] + " is not a trial of this grid");
    std::size_t rc = 1 + m.keys.size() + 1, tc = rc;
    for (const auto& x : m.metrics) r.values.push_back(number(x.time ? tr[tc++] : rr[rc++]));
    r.status = rr[rc];
    r.wall_s = number(tr[tc]).value_or(0.0);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace rlx
