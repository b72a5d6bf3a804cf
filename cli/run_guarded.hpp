#pragma once
// One catch-all for every subcommand, so no exception escapes main() (an abort, exit 134)
// and each kind of failure maps to one exit code:
//   ScenarioError, CheckpointError, ConfigError, std::logic_error (a value a component
//   refused), std::bad_alloc (a size too large to build)          -> 2, bad input;
//   IoError, std::filesystem::error (an output that cannot be written: disk full, --out a
//   file or under /proc; nothing half-written is left, the last checkpoint is intact)  -> 2;
//   any other std::exception                                        -> `io_code`.
#include <functional>
#include <string>

namespace rlx::cli {

// Runs `body` and returns its exit code, or the code of what it threw after logging it with
// spdlog::error, prefixed "rlx <command>: " for I/O failures.
int run_guarded(const std::string& command, const std::function<int()>& body, int io_code = 1);

}  // namespace rlx::cli
