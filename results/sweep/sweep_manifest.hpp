#pragma once
// DIR/sweep.json: what a sweep directory holds, written before the first trial runs. It
// lets --resume refuse an edited grid (by its content hash), lets `rlx merge` check that
// shard outputs belong to one grid, and names every trial without re-reading the grid.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/grid.hpp"

namespace rlx {

struct SweepManifest {
  std::string name, grid_file, hash;
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> settings;  // value texts per setting
  std::vector<std::uint64_t> seeds;
  struct Metric {
    std::string name;
    bool time = false;  // wall-clock: timing.csv, not results.csv
  };
  std::vector<Metric> metrics;
  std::vector<std::string> table_rows;
  std::vector<std::pair<std::string, std::string>> baseline;
  std::string best_by;  // table.best (empty = none)
  bool best_lowest = false;
  int shard_index = 1, shard_count = 1;  // this directory holds shard K of N (1-based)

  std::size_t trial_count() const { return settings.size() * seeds.size(); }
  std::size_t setting_of(std::size_t trial) const { return trial / seeds.size(); }
  std::uint64_t seed_of(std::size_t trial) const { return seeds[trial % seeds.size()]; }
  bool in_shard(std::size_t trial) const {
    return static_cast<int>(trial % static_cast<std::size_t>(shard_count)) == shard_index - 1;
  }
  // DIR-relative folder of a setting's trials: "trials/s003_hidden=100-100".
  std::string setting_dir(std::size_t setting) const;
};

SweepManifest make_manifest(const Grid& g, int shard_index, int shard_count);
std::string manifest_json(const SweepManifest& m);
// Throws std::runtime_error naming the file when it is missing or not a sweep manifest.
SweepManifest read_manifest(const std::string& path);

}  // namespace rlx
