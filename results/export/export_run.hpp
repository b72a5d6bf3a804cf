#pragma once
// `rlx export CHECKPOINT --format c|npz --out DIR`: every output is formed in memory first,
// then written with write_file_atomic, so a bad checkpoint or option writes nothing.
#include <string>
#include <vector>

#include "results/export/policy_export.hpp"

namespace rlx {

struct ExportOptions {
  std::string format = "c";  // c | npz
  std::string out_dir;
  std::string prefix = "rlx_policy";  // C: the function, the file names and every symbol
};

struct ExportOutcome {
  ExportedPolicy policy;
  std::vector<std::string> files;  // written, in order
};

// Throws CheckpointError / ScenarioError (unreadable checkpoint), ExportError (no network
// policy) and std::invalid_argument (a bad format or prefix) before writing anything.
ExportOutcome export_policy(const std::string& checkpoint, const ExportOptions& opt);

}  // namespace rlx
