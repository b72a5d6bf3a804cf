#include "results/sweep/sweep_merge.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "core/io/atomic_file.hpp"
#include "results/sweep/sweep_manifest.hpp"
#include "results/sweep/sweep_outputs.hpp"
#include "scenarios/scenario.hpp"

namespace rlx {
namespace {

bool same_metrics(const SweepManifest& a, const SweepManifest& b) {
  if (a.metrics.size() != b.metrics.size()) return false;
  for (std::size_t i = 0; i < a.metrics.size(); ++i)
    if (a.metrics[i].name != b.metrics[i].name || a.metrics[i].time != b.metrics[i].time)
      return false;
  return true;
}

// The grid's hash alone does not prove that a shard's sweep.json describes that grid (the
// file may be edited or damaged): every count and list merge indexes with must agree with the
// first input's, so a trial index valid for the shard is valid for the merged table.
void check_same_grid(const SweepManifest& m, const SweepManifest& first, const std::string& dir,
                     const std::string& first_dir) {
  std::string what;
  if (m.keys != first.keys)
    what = "keys";
  else if (m.settings != first.settings)
    what = fmt::format("settings ({} against {})", m.settings.size(), first.settings.size());
  else if (m.seeds != first.seeds)
    what = fmt::format("seeds ({} against {})", m.seeds.size(), first.seeds.size());
  else if (!same_metrics(m, first))
    what = "metrics";
  else if (m.table_rows != first.table_rows || m.baseline != first.baseline)
    what = "table";
  else if (m.name != first.name)
    what = "name";
  else if (m.shard_count != first.shard_count)
    what = fmt::format("shard count ({} against {})", m.shard_count, first.shard_count);
  if (!what.empty())
    throw ScenarioError(fmt::format(
        "{}/sweep.json: claims grid hash {} of {}/sweep.json but lists other {}; expected "
        "unedited shard directories of one grid",
        dir, m.hash, first_dir, what));
}

}  // namespace

MergeSummary merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw ScenarioError("rlx merge: no input directories");
  MergeSummary sum;
  SweepManifest merged;
  std::vector<std::optional<TrialResult>> by_trial;
  std::vector<std::string> owner;
  for (const auto& dir : dirs) {
    SweepManifest m;
    std::vector<TrialResult> rs;
    try {
      m = read_manifest(dir + "/sweep.json");
      if (!std::filesystem::exists(dir + "/results.csv"))
        throw std::runtime_error("'" + dir +
                                 "/results.csv' is missing: the sweep there has not finished "
                                 "(continue it with rlx sweep --resume)");
      rs = read_sweep_results(dir, m);
    } catch (const std::runtime_error& e) {
      throw ScenarioError(e.what());
    }
    if (sum.inputs == 0) {
      merged = m;
      by_trial.resize(m.trial_count());
      owner.resize(m.trial_count());
    } else if (m.hash != merged.hash) {
      throw ScenarioError(fmt::format(
          "{}/sweep.json: grid hash {} differs from {} in {}/sweep.json; expected shards of one "
          "grid (same grid file, base scenario and --set values)",
          dir, m.hash, merged.hash, dirs.front()));
    } else {
      check_same_grid(m, merged, dir, dirs.front());
    }
    ++sum.inputs;
    for (auto& r : rs) {
      if (r.trial >= by_trial.size())  // read_sweep_results checks it against m; m is merged's
        throw ScenarioError(
            fmt::format("{}/results.csv: trial {} is not one of the {} trials of "
                        "the grid",
                        dir, r.trial, by_trial.size()));
      if (by_trial[r.trial])
        throw ScenarioError(fmt::format("trial {} is in both {} and {}; expected disjoint shards",
                                        r.trial, owner[r.trial], dir));
      owner[r.trial] = dir;
      by_trial[r.trial] = std::move(r);
    }
  }
  std::vector<TrialResult> all;
  std::string missing;
  int n_missing = 0;
  for (std::size_t i = 0; i < by_trial.size(); ++i) {
    if (by_trial[i]) {
      all.push_back(*by_trial[i]);
      sum.failed += all.back().status != "ok";
    } else if (++n_missing <= 8) {
      missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    }
  }
  if (n_missing > 0)
    throw ScenarioError(fmt::format(
        "rlx merge: {} of {} trials are in none of the inputs (trial {}{}); expected the "
        "finished directories of all {} shards",
        n_missing, by_trial.size(), missing, n_missing > 8 ? ", ..." : "", merged.shard_count));
  merged.shard_index = 1;
  merged.shard_count = 1;
  const SweepFiles files = sweep_files(merged, all);
  std::filesystem::create_directories(out_dir);
  write_file_atomic(out_dir + "/sweep.json", manifest_json(merged));
  write_sweep_files(out_dir, files);
  sum.trials = static_cast<int>(all.size());
  return sum;
}

}  // namespace rlx
