#pragma once
// DIR/seed<k>/complete.json: a trial's completion marker. A trial's files are committed as
// one unit: checkpoint, summary.json, the CSVs, and then, written last and atomically, this
// marker, naming the trial's final status and step. --resume (train and sweep) takes a
// trial as finished only when its marker is there; without one, whatever else the
// directory holds is a commit in progress, and the trial continues from its checkpoint
// (or, when the checkpoint is the final one, writes the rest of the commit again).
#include <optional>
#include <string>

namespace rlx {

struct TrialMarker {
  std::string status;  // "ok" or "failed: <reason>"
  long steps = 0;      // env steps the trial ended at
};

std::string trial_marker_path(const std::string& trial_dir);

// Throws IoError (core/io/atomic_file.hpp) when it cannot be written.
void write_trial_marker(const std::string& trial_dir, const TrialMarker& m);

// nullopt when there is none; throws CheckpointError naming the file when it is damaged.
std::optional<TrialMarker> read_trial_marker(const std::string& trial_dir);

}  // namespace rlx
