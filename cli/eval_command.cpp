#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "cli/commands.hpp"
#include "cli/run_guarded.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/safetensors.hpp"
#include "results/eval/eval_run.hpp"
#include "scenarios/scenario.hpp"

namespace rlx::cli {

int run_eval(const std::string& checkpoint, const std::vector<std::string>& overrides, int episodes,
             unsigned long long seed, const std::string& out) {
  EvalOutcome r;
  // Everything that fails here is about the checkpoint or the scenario: exit 2.
  const int code = run_guarded(
      "eval",
      [&] {
        EvalOptions opt;
        opt.episodes = episodes;
        opt.seed = seed;
        opt.overrides = overrides;
        r = evaluate_checkpoint(checkpoint, opt);
        if (!out.empty()) write_file_atomic(out + "/eval.csv", r.csv);
        return 0;
      },
      2);
  if (code != 0) return code;
  std::cout << fmt::format("{} ({} after {} steps): {} episode{}, return {:.6g} +- {:.3g} (std)",
                           r.scenario_name, r.learner, r.trained_steps, r.episodes,
                           r.episodes == 1 ? "" : "s", r.mean_return, r.std_return);
  if (r.success_rate >= 0) std::cout << fmt::format(", success {:.0f}%", 100 * r.success_rate);
  if (r.has_error)
    std::cout << fmt::format(", mean final error {:.4g} (mean square {:.4g}, rms {:.4g})",
                             r.mean_final_error, r.mean_sq_final_error, r.rms_final_error);
  std::cout << (out.empty() ? "" : ", episodes in " + out + "/eval.csv") << "\n";
  // The control metrics' means (docs/evaluation.md); never settling counts as the episode.
  const auto& names = ControlMetrics::names();
  std::string metrics;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (r.control.defined[i] > 0 || (names[i] == "settling_time" && r.has_control_error))
      metrics +=
          fmt::format("{}{} {:.4g}", metrics.empty() ? "" : ", ", names[i], r.control.mean[i]);
  if (!metrics.empty()) std::cout << "mean over episodes: " << metrics << "\n";
  return 0;
}

}  // namespace rlx::cli
