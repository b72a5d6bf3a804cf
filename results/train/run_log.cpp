#include "results/train/run_log.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>

namespace rlx {

std::shared_ptr<spdlog::logger> open_run_log(const std::string& dir) {
  try {
    auto sink = std::make_shared<spdlog::sinks::basic_file_sink_st>(dir + "/run.log", false);
    auto log = std::make_shared<spdlog::logger>("run", std::move(sink));
    log->set_pattern("%Y-%m-%d %H:%M:%S.%e %l: %v");
    log->set_level(spdlog::level::info);
    log->flush_on(spdlog::level::info);  // a killed trial keeps its log up to the kill
    return log;
  } catch (const spdlog::spdlog_ex& e) {
    throw std::runtime_error(dir + "/run.log: " + e.what());
  }
}

void log_start(spdlog::logger& log, const Scenario& s, const Trainer& trainer, std::uint64_t seed,
               const std::string& ckpt_path) {
  if (trainer.step() > 0)
    log.info("resuming at step {} from {}", trainer.step(), ckpt_path);
  else
    log.info("rlx {} train: scenario '{}' from {}, plant {}, learner {}, {} steps", RLX_VERSION,
             s.name, s.source_file, s.plant.type, s.learner.type, s.train.steps);
  log.info(
      "seed {}: RNG streams derived from it (docs/architecture.md): learner 0, network init "
      "7, env 100+i, evaluation 1000000+k",
      seed);
}

void log_evals(spdlog::logger& log, const Trainer& t, std::size_t from) {
  for (std::size_t i = from; i < t.evals().size(); ++i) {
    const EvalRecord& e = t.evals()[i];
    log.info("eval at step {}: return {:.6g} +- {:.3g} (std over episodes), mean length {:.4g}{}",
             e.steps, e.mean_return, e.std_return, e.mean_length,
             e.success_rate >= 0 ? fmt::format(", success {:.0f}%", 100 * e.success_rate) : "");
  }
}

void log_finish(spdlog::logger& log, const Trainer& t, const std::string& status) {
  const TrainerTimings& tm = t.timings();
  if (tm.clipped_actions > 0)
    log.warn("{} action components were clipped to the input bounds in this session",
             tm.clipped_actions);
  const std::string split =
      fmt::format("act {:.3g} s, env {:.3g} s, update {:.3g} s, eval {:.3g} s", tm.act_s, tm.env_s,
                  tm.update_s, tm.eval_s);
  if (t.threshold_reached())
    log.info("train.stop_when met by the evaluation at step {} ({:.3g} s)", t.steps_to_threshold(),
             t.time_to_threshold());
  if (status.rfind("failed", 0) == 0)
    log.error("{} at step {}; time split: {}", status, t.step(), split);
  else
    log.info("{} at step {} after {:.3g} s ({:.0f} steps/s); time split: {}", status, t.step(),
             t.wall_seconds(), t.step() / std::max(1e-9, t.wall_seconds()), split);
}

}  // namespace rlx
