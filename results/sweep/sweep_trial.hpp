#pragma once
// One trial of a sweep: train one setting with one seed (as `rlx train` does, in its own
// directory), then compute the grid's metrics from the trial's files and checkpoint. The
// result is written last, atomically, as result.json: a trial either has one or is redone.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/grid.hpp"

namespace rlx {

struct TrialResult {
  std::size_t trial = 0;
  std::string status = "ok";                  // "ok" or "failed: <reason>"
  std::vector<std::optional<double>> values;  // one per grid metric; none when undefined
  double wall_s = 0.0;                        // training wall-clock seconds
};

// Trains trial `trial` of the grid in `setting_dir`/seed<k> (continuing from a checkpoint
// found there) and evaluates its metrics. Exceptions of the trial become a failed status.
// Returns nullopt when `stop_requested` interrupted it (checkpointed; rerun to continue).
// `on_progress` (may be empty) hears the fraction of the training budget done. With
// `tensorboard_dir` the trial also writes TensorBoard events to tensorboard_dir/seed<k>/.
std::optional<TrialResult> run_sweep_trial(const Grid& g, std::size_t trial,
                                           const std::string& setting_dir,
                                           const volatile int* stop_requested,
                                           std::function<void(double)> on_progress = {},
                                           int env_threads = 1,
                                           const std::string& tensorboard_dir = "");

// result.json beside the trial's files.
std::string trial_result_path(const std::string& setting_dir, std::uint64_t seed);
void write_trial_result(const std::string& path, const TrialResult& r,
                        const std::vector<MetricSpec>& metrics);
// nullopt when the file does not exist; throws std::runtime_error when it is unreadable.
std::optional<TrialResult> read_trial_result(const std::string& path,
                                             const std::vector<MetricSpec>& metrics);

}  // namespace rlx
