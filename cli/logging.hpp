#pragma once
// Diagnostics go through spdlog's default logger, which main() points at stderr: errors and
// warnings carry an "error: " / "warning: " prefix, info lines are printed as they are.
// A command's result (a summary, a table) goes to stdout, never through the logger.
#include <string>

namespace rlx::cli {

// `level`: trace | debug | info | warn | error | off. `quiet` lowers it to warnings and
// turns progress lines off. Throws std::invalid_argument for an unknown level.
void setup_logging(const std::string& level, bool quiet);

// False under --quiet: progress lines and per-trial info are not printed.
bool progress_enabled();

}  // namespace rlx::cli
