#pragma once
// run.log in each trial directory: what was run, the resolved seeds, the evaluations, the
// warnings (clipped actions, failures) and where the time went. A human-readable companion
// of summary.json; it holds wall-clock times, so it is not part of the deterministic outputs.
// Appended to on --resume, so one file tells a trial's whole story.
#include <memory>
#include <string>

namespace spdlog {
class logger;
}

namespace rlx {

// A logger of its own (not spdlog's registry, so trials in parallel threads never share one)
// writing DIR/run.log; throws std::runtime_error when the file cannot be opened.
std::shared_ptr<spdlog::logger> open_run_log(const std::string& dir);

}  // namespace rlx
