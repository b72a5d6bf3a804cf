#pragma once
// The files a finished sweep (or shard, or merge) writes from its trial results:
//   results.csv  trial, every varied key, seed, each metric, status   (deterministic)
//   timing.csv   trial, every varied key, seed, time metrics, wall_s  (wall clock)
//   table.csv, table.md  grouped by setting (results/sweep/sweep_table.hpp)
// Everything is derived from the trial results alone, so a merge of shards writes the same
// bytes as one machine that ran them all.
#include <string>
#include <vector>

#include "results/sweep/sweep_manifest.hpp"
#include "results/sweep/sweep_trial.hpp"

namespace rlx {

struct SweepFiles {
  std::string results_csv, timing_csv, table_csv, table_md;
};

// `results`: the trials of this directory, in trial order. Throws std::invalid_argument for
// a baseline that matches no setting.
SweepFiles sweep_files(const SweepManifest& m, const std::vector<TrialResult>& results);
void write_sweep_files(const std::string& dir, const SweepFiles& f);

// results.csv and timing.csv of a sweep directory back into trial results (for merge).
// Throws std::runtime_error naming the file for a missing, ragged or foreign table.
std::vector<TrialResult> read_sweep_results(const std::string& dir, const SweepManifest& m);

}  // namespace rlx
