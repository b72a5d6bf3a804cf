#pragma once
// `rlx merge DIR... --out OUT`: joins the outputs of shards (or any sweep directories of
// one grid with disjoint finished trials) into one results.csv, timing.csv and table, equal
// byte for byte to what one machine running every trial writes.
#include <string>
#include <vector>

namespace rlx {

struct MergeSummary {
  int trials = 0, failed = 0, inputs = 0;
};

// Throws ScenarioError when an input is not a finished sweep directory, the inputs come from
// different grids, a trial appears twice or a trial is in none of them; nothing is written.
MergeSummary merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace rlx
