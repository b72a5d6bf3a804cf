#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/logging.hpp"
#include "cli/run_guarded.hpp"
#include "core/io/safetensors.hpp"
#include "results/table/statistics.hpp"
#include "results/train/default_out.hpp"
#include "results/train/resume_hint.hpp"
#include "results/train/train_run.hpp"

namespace rlx::cli {
int run_train(const std::string& file, const std::vector<std::string>& overrides,
              const std::string& out_arg, const std::vector<unsigned long long>& seeds, bool resume,
              bool force, int env_threads, const std::string& tensorboard_dir) {
  // Bad input and outputs that cannot be written (disk full, --out a file) exit 2.
  return run_guarded("train", [&] {
    if (resume && force)
      throw ScenarioError("--resume and --force exclude each other: continue or start over");
    Scenario s = load_scenario(file, overrides);
    if (!seeds.empty()) s.train.seeds.assign(seeds.begin(), seeds.end());
    const std::string name = s.name.empty() ? std::filesystem::path(file).stem().string() : s.name;
    const std::string out = out_arg.empty() ? default_train_out(name, resume || force) : out_arg;
    prepare_train_out(out, s.train.seeds, resume, force);
    if (out_arg.empty())
      spdlog::info("train: writing {}/ (no --out given: runs/<scenario name>, numbered when taken)",
                   out);
    TrainOptions opt;
    opt.out_dir = out;
    opt.resume = resume;
    opt.log = progress_enabled() ? &std::cerr : nullptr;
    opt.tty = ::isatty(STDERR_FILENO) != 0;
    opt.stop_requested = install_interrupt_handler();
    opt.env_threads = env_threads;
    opt.tensorboard_dir = tensorboard_dir;
    if (env_threads > s.train.n_envs)
      spdlog::warn(
          "--env-threads {}: train.n_envs is {}, so {} thread(s) step its envs (raise "
          "train.n_envs to use more)",
          env_threads, s.train.n_envs, s.train.n_envs);
    int failed = 0;
    std::vector<double> finals;
    for (std::size_t i = 0; i < s.train.seeds.size(); ++i) {
      const auto seed = s.train.seeds[i];
      opt.trial_number = static_cast<int>(i + 1);
      opt.trial_count = static_cast<int>(s.train.seeds.size());
      const TrialOutcome t = train_trial(s, seed, opt);
      if (t.status == "interrupted") {
        std::vector<std::string> extra;
        for (const auto k : seeds) extra.insert(extra.end(), {"--seed", std::to_string(k)});
        spdlog::warn("train: interrupted; continue with {}",
                     resume_command("train", file, out, overrides, extra));
        return interrupted_exit_code(*opt.stop_requested);
      }
      if (t.status != "ok") ++failed;
      if (t.status == "ok") finals.push_back(t.final_eval.mean_return);
      std::cout << fmt::format(
          "seed {}: {}{}, {} steps, final eval {:.6g} +- {:.3g} (std over {} episode{}){} -> {}\n",
          t.seed, t.status, t.skipped ? " (already finished)" : "", t.steps,
          t.final_eval.mean_return, t.final_eval.std_return, s.train.eval.episodes,
          s.train.eval.episodes == 1 ? "" : "s",
          t.final_eval.success_rate >= 0
              ? fmt::format(", success {:.0f}%", 100 * t.final_eval.success_rate)
              : std::string(),
          t.dir);
    }
    if (finals.size() > 1)
      std::cout << fmt::format(
          "mean over {} seeds: final eval {:.6g} +- {:.3g} (95% CI of the mean over seeds), "
          "std over seeds {:.3g}\n",
          finals.size(), mean_of(finals), ci95_half_width(finals), sample_std(finals));
    return failed ? 1 : 0;
  });
}

}  // namespace rlx::cli
