#pragma once
// `rlx sweep GRID`: every (setting, seed) of a grid is a trial, run on a pool of worker
// threads, each trial single-threaded and owning its RNG streams (derived from its seed
// alone), so results do not depend on --jobs, scheduling or sharding. Layout of DIR:
//   sweep.json                       the manifest (grid hash, keys, settings, shard)
//   trials/s<NNN>_<values>/seed<k>/  what `rlx train` writes, plus result.json
//   results.csv timing.csv table.csv table.md   once every trial of this shard is done
#include <iosfwd>
#include <string>

#include "scenarios/grid.hpp"

namespace rlx {

struct SweepOptions {
  std::string out_dir = "sweep";
  int jobs = 0;                          // worker threads; 0 = the number of cores
  bool resume = false;                   // continue a sweep in out_dir (same grid hash required)
  int shard_index = 1, shard_count = 1;  // run the trials i with i % count == index - 1
  std::ostream* log = nullptr;           // progress line (stderr), or none
  bool tty = false;                      // overwrite one progress line
  const volatile int* stop_requested = nullptr;  // Ctrl-C: checkpoint running trials, stop
  int env_threads = 1;                           // threads per trial for its envs
  // `rlx sweep --tensorboard DIR`: each trial's events in DIR/trials/<setting>/seed<k>/, so one
  // TensorBoard log directory shows every setting and seed.
  std::string tensorboard_dir;
};

struct SweepSummary {
  int trials = 0;   // trials of this shard
  int ran = 0;      // run (or continued) by this invocation
  int skipped = 0;  // already finished (--resume)
  int failed = 0;   // recorded as failed (this invocation or before)
  bool interrupted = false;
  std::string out_dir;
};

// Builds every setting's env and learner once (`rlx validate`, and run_sweep before anything
// is written): a hyperparameter only the learner checks fails as bad input (ScenarioError).
void check_grid_builds(const Grid& g);

// Throws ScenarioError for bad input (a hyperparameter no learner accepts, a directory that
// holds another sweep, a grid that changed since the sweep started): nothing is written then.
SweepSummary run_sweep(const Grid& g, const SweepOptions& opt);

}  // namespace rlx
