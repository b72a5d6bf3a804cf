#pragma once
// run.log in each trial directory: what was run, the resolved seeds, the evaluations, the
// warnings (clipped actions, failures) and where the time went. A human-readable companion
// of summary.json; it holds wall-clock times, so it is not part of the deterministic outputs.
// Appended to on --resume, so one file tells a trial's whole story.
#include <cstdint>
#include <memory>
#include <string>

#include "core/learn/trainer.hpp"
#include "scenarios/scenario.hpp"

namespace spdlog {
class logger;
}

namespace rlx {

// A logger of its own (not spdlog's registry, so trials in parallel threads never share one)
// writing DIR/run.log; throws std::runtime_error when the file cannot be opened.
std::shared_ptr<spdlog::logger> open_run_log(const std::string& dir);

// The lines of a trial: how it starts (or resumes), each evaluation, how it ends.
void log_start(spdlog::logger& log, const Scenario& s, const Trainer& trainer, std::uint64_t seed,
               const std::string& ckpt_path);

// Evaluations not yet in run.log, from index `from`.
void log_evals(spdlog::logger& log, const Trainer& t, std::size_t from);

void log_finish(spdlog::logger& log, const Trainer& t, const std::string& status);

}  // namespace rlx
