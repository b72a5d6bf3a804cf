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
#include "results/sweep/sweep_merge.hpp"
#include "results/sweep/sweep_run.hpp"
#include "results/train/resume_hint.hpp"

namespace rlx::cli {
namespace {

// "K/N" from --shard, else Slurm's job-array variables, else 1/1.
bool parse_shard(const std::string& text, int& k, int& n) {
  if (text.empty()) {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
    if (!id || !count) return true;
    const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
    // Arrays may start at 0 or 1 (--array=0-3 or 1-4): the K-th task is ID - MIN + 1.
    k = std::atoi(id) - (min ? std::atoi(min) : 0) + 1;
    n = std::atoi(count);
    spdlog::info("sweep: shard {}/{} from SLURM_ARRAY_TASK_ID={}", k, n, id);
    return k >= 1 && k <= n;
  }
  const auto slash = text.find('/');
  if (slash == std::string::npos) return false;
  char* end = nullptr;
  k = static_cast<int>(std::strtol(text.c_str(), &end, 10));
  if (end != text.c_str() + slash) return false;
  n = static_cast<int>(std::strtol(text.c_str() + slash + 1, &end, 10));
  return *end == '\0' && n >= 1 && k >= 1 && k <= n;
}

}  // namespace

int run_sweep(const std::string& file, const std::vector<std::string>& overrides,
              const std::string& out, int jobs, bool resume, const std::string& shard,
              int env_threads, const std::string& tensorboard_dir) {
  // Bad input and outputs that cannot be written (disk full, --out a file) exit 2.
  return run_guarded("sweep", [&] {
    SweepOptions opt;
    if (!parse_shard(shard, opt.shard_index, opt.shard_count)) {
      spdlog::error("--shard {}: expected K/N with 1 <= K <= N, e.g. --shard 2/4",
                    shard.empty() ? "(from SLURM_ARRAY_TASK_ID/COUNT)" : shard);
      return 2;
    }
    const Grid g = load_grid(file, overrides);
    opt.out_dir = out.empty() ? "sweeps/" + g.name : out;
    opt.jobs = jobs;
    opt.resume = resume;
    opt.log = progress_enabled() ? &std::cerr : nullptr;
    opt.tty = ::isatty(STDERR_FILENO) != 0;
    opt.stop_requested = install_interrupt_handler();
    opt.env_threads = env_threads;
    opt.tensorboard_dir = tensorboard_dir;
    if (!tensorboard_dir.empty()) {
      // Before the sweep writes anything: an unusable --tensorboard is bad input (exit 2).
      std::error_code ec;
      std::filesystem::create_directories(tensorboard_dir, ec);
      if (ec || ::access(tensorboard_dir.c_str(), W_OK) != 0) {
        spdlog::error("--tensorboard {}: cannot create or write the directory{}", tensorboard_dir,
                      ec ? ": " + ec.message() : std::string());
        return 2;
      }
    }
    const SweepSummary s = run_sweep(g, opt);
    if (s.interrupted) {
      std::vector<std::string> extra;
      if (!shard.empty()) extra = {"--shard", shard};
      spdlog::warn("sweep: interrupted; {} of {} trials finished; continue with {}",
                   s.skipped + s.ran, s.trials,
                   resume_command("sweep", file, s.out_dir, overrides, extra));
      return interrupted_exit_code(*opt.stop_requested);
    }
    std::cout << fmt::format(
        "{}: {} trials ({} run now, {} already done), {} failed -> {}/results.csv, table.csv, "
        "table.md\n",
        g.name, s.trials, s.ran, s.skipped, s.failed, s.out_dir);
    return s.failed ? 1 : 0;
  });
}

int run_merge(const std::vector<std::string>& dirs, const std::string& out) {
  return run_guarded("merge", [&] {
    const MergeSummary s = merge_sweeps(dirs, out);
    std::cout << fmt::format("merged {} directories: {} trials, {} failed -> {}/results.csv\n",
                             s.inputs, s.trials, s.failed, out);
    return 0;
  });
}

}  // namespace rlx::cli
