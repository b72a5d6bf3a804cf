#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/logging.hpp"
#include "core/io/safetensors.hpp"
#include "results/train_run.hpp"

namespace rlx::cli {
int run_train(const std::string& file, const std::vector<std::string>& overrides,
              const std::string& out, const std::vector<unsigned long long>& seeds, bool resume) {
  try {
    Scenario s = load_scenario(file, overrides);
    if (!seeds.empty()) s.train.seeds.assign(seeds.begin(), seeds.end());
    TrainOptions opt;
    opt.out_dir = out;
    opt.resume = resume;
    opt.log = progress_enabled() ? &std::cerr : nullptr;
    opt.tty = ::isatty(STDERR_FILENO) != 0;
    opt.stop_requested = install_interrupt_handler();
    int failed = 0;
    for (auto seed : s.train.seeds) {
      const TrialOutcome t = train_trial(s, seed, opt);
      if (t.status == "interrupted") return 130;
      if (t.status != "ok") ++failed;
      std::cout << fmt::format(
          "seed {}: {}{}, {} steps, final eval {:.6g} +- {:.3g}{} -> {}\n", t.seed, t.status,
          t.skipped ? " (already finished)" : "", t.steps, t.final_eval.mean_return,
          t.final_eval.std_return,
          t.final_eval.success_rate >= 0
              ? fmt::format(", success {:.0f}%", 100 * t.final_eval.success_rate)
              : std::string(),
          t.dir);
    }
    return failed ? 1 : 0;
  } catch (const ScenarioError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const CheckpointError& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}

}  // namespace rlx::cli
