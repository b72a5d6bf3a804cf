#include "results/train/trial_marker.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"
#include "core/io/bounded_read.hpp"
#include "core/io/safetensors.hpp"

namespace rlx {

std::string trial_marker_path(const std::string& trial_dir) { return trial_dir + "/complete.json"; }

void write_trial_marker(const std::string& trial_dir, const TrialMarker& m) {
  const nlohmann::json j = {{"status", m.status}, {"steps", m.steps}};
  write_file_atomic(trial_marker_path(trial_dir), j.dump(2) + "\n");
}

std::optional<TrialMarker> read_trial_marker(const std::string& trial_dir) {
  const std::string path = trial_marker_path(trial_dir);
  if (!std::ifstream(path)) return std::nullopt;
  try {
    const nlohmann::json j =
        nlohmann::json::parse(read_file_bounded(path, kMaxRunFileBytes, "run-file"));
    return TrialMarker{j.at("status").get<std::string>(), j.at("steps").get<long>()};
  } catch (const std::exception& e) {
    // Written atomically, so only a hand edit or a damaged disk gets here.
    throw CheckpointError("'" + path + "' is not a trial completion marker (" + e.what() +
                          "); delete it to rerun the trial from its checkpoint");
  }
}

}  // namespace rlx
