#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "cli/commands.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/safetensors.hpp"
#include "results/eval_run.hpp"
#include "scenarios/scenario.hpp"

namespace rlx::cli {

int run_eval(const std::string& checkpoint, const std::vector<std::string>& overrides, int episodes,
             unsigned long long seed, const std::string& out) {
  EvalOutcome r;
  try {
    EvalOptions opt;
    opt.episodes = episodes;
    opt.seed = seed;
    opt.overrides = overrides;
    r = evaluate_checkpoint(checkpoint, opt);
    if (!out.empty()) write_file_atomic(out + "/eval.csv", r.csv);
  } catch (const CheckpointError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const ScenarioError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::runtime_error& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  std::cout << fmt::format("{} ({} after {} steps): {} episodes, return {:.6g} +- {:.3g}",
                           r.scenario_name, r.learner, r.trained_steps, r.episodes, r.mean_return,
                           r.std_return);
  if (r.success_rate >= 0) std::cout << fmt::format(", success {:.0f}%", 100 * r.success_rate);
  if (r.has_error) std::cout << fmt::format(", mean final error {:.4g}", r.mean_final_error);
  std::cout << (out.empty() ? "" : ", episodes in " + out + "/eval.csv") << "\n";
  return 0;
}

}  // namespace rlx::cli
