#pragma once
// What changed between the grid a sweep directory was started with and the grid given now,
// for the message of a refused `rlx sweep --resume` ("learner.gamma is 0.99 in the sweep's
// trials, 0.9 now"), so that the user knows which edit or --set value to undo.
#include <string>

#include "results/sweep/sweep_manifest.hpp"
#include "scenarios/grid.hpp"

namespace rlx {

// `before` is the manifest read from `out_dir`/sweep.json, `now` the manifest of grid `g`.
// Compares the keys, the settings, the seeds and the metrics of the manifests, then each
// setting's resolved scenario with the config.yaml of its first trial on disk. Returns a
// phrase such as "train.steps is 150000 in the sweep's trials, 1000 now", or a general one
// when the difference is in nothing the directory records.
std::string describe_grid_change(const SweepManifest& before, const SweepManifest& now,
                                 const Grid& g, const std::string& out_dir);

}  // namespace rlx
