#include "results/sweep/sweep_run.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <mutex>
#include <ostream>
#include <thread>

#include "core/io/atomic_file.hpp"
#include "results/sweep/grid_change.hpp"
#include "results/sweep/sweep_manifest.hpp"
#include "results/sweep/sweep_outputs.hpp"
#include "results/sweep/sweep_trial.hpp"
#include "results/train/progress_line.hpp"
#include "results/train/train_run.hpp"
#include "scenarios/build_env.hpp"

namespace rlx {
namespace {

namespace fs = std::filesystem;

double now_s() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

// "trials 5/12 done (1 failed), 2 running (40%, 85%), 35 s, ETA 48 s", one line, under a
// mutex. Running trials report their fraction done, so on a terminal the line (and its ETA,
// from the work done: finished trials plus the fractions) moves within trials too.
class Progress {
 public:
  Progress(const SweepOptions& opt, int total, int done, int failed)
      : opt_(opt),
        line_(opt.log, opt.tty),
        total_(total),
        done_(done),
        failed_(failed),
        start_done_(done),
        t0_(now_s()) {}

  // A running trial's slot, for advance().
  std::size_t started() {
    std::lock_guard lock(mu_);
    ++running_;
    std::size_t slot = 0;
    while (slot < fraction_.size() && fraction_[slot] >= 0) ++slot;
    if (slot == fraction_.size()) fraction_.push_back(0.0);
    fraction_[slot] = 0.0;
    if (opt_.tty) print(false);  // a log file gets a line per finished trial only
    return slot;
  }
  void advance(std::size_t slot, double fraction) {
    std::lock_guard lock(mu_);
    fraction_[slot] = std::clamp(fraction, 0.0, 1.0);
    const double t = now_s();
    if (opt_.tty && t - last_print_ >= 0.25) print(false);
  }
  void finished(std::size_t slot, bool failed, bool interrupted) {
    std::lock_guard lock(mu_);
    fraction_[slot] = -1.0;  // free
    --running_;
    if (!interrupted) {
      ++done_;
      failed_ += failed ? 1 : 0;
    }
    print(false);
  }
  void close() {
    std::lock_guard lock(mu_);
    print(true);
  }

 private:
  void print(bool final_line) {
    last_print_ = now_s();
    const double elapsed = last_print_ - t0_;
    double work = done_ - start_done_;  // trials' worth of work done in this session
    std::string fractions;
    for (double f : fraction_)
      if (f >= 0) {
        work += f;
        fractions += fmt::format("{}{:.0f}%", fractions.empty() ? "" : ", ", 100 * f);
      }
    std::string eta = "ETA -";
    const double left = total_ - done_ - (work - (done_ - start_done_));
    if (work > 0) eta = fmt::format("ETA {:.0f} s", elapsed / work * left);
    const std::string line = fmt::format(
        "sweep: trials {}/{} done ({} failed), {} running{}, {:.0f} s, {}", done_, total_, failed_,
        running_, fractions.empty() || final_line ? "" : " (" + fractions + ")", elapsed, eta);
    if (final_line)
      line_.finish(line);
    else
      line_.update(line);
  }

  const SweepOptions& opt_;
  ProgressLine line_;
  std::mutex mu_;
  int total_, done_, failed_, start_done_, running_ = 0;
  std::vector<double> fraction_;  // per slot: a running trial's fraction done, -1 when free
  double t0_, last_print_ = 0.0;
};

void prepare_directory(const Grid& g, const SweepManifest& m, const SweepOptions& opt) {
  const std::string manifest_path = opt.out_dir + "/sweep.json";
  std::error_code ec;
  if (fs::exists(opt.out_dir, ec) && !fs::is_directory(opt.out_dir, ec))
    throw IoError("--out '" + opt.out_dir + "' is a file; expected a directory");
  if (fs::exists(manifest_path)) {
    if (!opt.resume)
      throw ScenarioError(opt.out_dir +
                          ": already holds a sweep (sweep.json); continue it with --resume or "
                          "choose another --out");
    SweepManifest old;
    try {
      old = read_manifest(manifest_path);
    } catch (const std::runtime_error& e) {
      throw ScenarioError(std::string(e.what()) + "; choose another --out");
    }
    if (old.hash != m.hash)
      throw ScenarioError(fmt::format(
          "{}: --resume: the grid changed since this sweep started ({}; content hash {} then, "
          "{} now); refusing to mix results of two grids. Undo the edit or --set value, or run "
          "it into another --out.",
          manifest_path, describe_grid_change(old, m, g, opt.out_dir), old.hash, m.hash));
    if (old.shard_index != m.shard_index || old.shard_count != m.shard_count)
      throw ScenarioError(fmt::format(
          "{}: --resume: this directory holds shard {}/{}, not {}/{}; expected the same --shard",
          manifest_path, old.shard_index, old.shard_count, m.shard_index, m.shard_count));
    // What a killed writer left ("<file>.tmp.<pid>"), here and in every trial directory.
    if (const int n = remove_stale_temporaries(opt.out_dir); n > 0 && opt.log)
      *opt.log << fmt::format("sweep: removed {} temporary file{} a killed run left\n", n,
                              n == 1 ? "" : "s");
    return;
  }
  // A sweep killed while writing sweep.json left only its temporary: nothing of a sweep.
  if (fs::exists(opt.out_dir) && !fs::is_empty(opt.out_dir) &&
      holds_only_stale_temporaries(opt.out_dir))
    remove_stale_temporaries(opt.out_dir);
  if (fs::exists(opt.out_dir) && !fs::is_empty(opt.out_dir))
    throw ScenarioError(opt.out_dir +
                        ": exists and is not empty (and holds no sweep.json); expected a new or "
                        "empty --out directory");
  create_directory(opt.out_dir);
  write_file_atomic(manifest_path, manifest_json(m));
}

}  // namespace

void check_grid_builds(const Grid& g) {
  for (std::size_t i = 0; i < g.settings.size(); ++i) {
    const auto& s = g.settings[i];
    if (g.settings.size() >= 2000 && i > 0 && i % 1000 == 0)
      spdlog::info("{}: built {} of {} settings", g.source_file, i, g.settings.size());
    auto env = make_env(s.scenario);
    make_metric_recorder(s.scenario, *env);
    Rng rng(0);
    make_learner(s.scenario, *env, s.scenario.train.n_envs, rng);
  }
}

namespace {

// This shard's trials, the results already on disk (--resume) and the positions still to run.
struct ShardTrials {
  std::vector<std::size_t> mine;                    // trial indices of this shard
  std::vector<std::optional<TrialResult>> results;  // per position in `mine`
  std::vector<std::size_t> todo;                    // positions in `mine` without a result
};

// A failure of the sweep's own output (disk full), as rlx before 0.1 recorded it in a trial's
// result.json: no result of the trial, so --resume runs it again. (This rlx stops the sweep on
// such an error instead of recording it.) A diverging trial (NaN, solver failure) stays failed.
bool is_io_failure(const std::string& status) {
  return status.rfind("failed: cannot write '", 0) == 0 ||
         status.find("No space left on device") != std::string::npos ||
         status.find("Disk quota exceeded") != std::string::npos;
}

ShardTrials read_shard(const Grid& g, const SweepManifest& m, const SweepOptions& opt,
                       SweepSummary& sum) {
  ShardTrials t;
  for (std::size_t i = 0; i < m.trial_count(); ++i)
    if (m.in_shard(i)) t.mine.push_back(i);
  t.results.resize(t.mine.size());
  sum.trials = static_cast<int>(t.mine.size());
  for (std::size_t k = 0; k < t.mine.size(); ++k) {
    const std::size_t s = m.setting_of(t.mine[k]);
    const std::string path =
        trial_result_path(opt.out_dir + "/" + m.setting_dir(s), m.seed_of(t.mine[k]));
    try {
      t.results[k] = read_trial_result(path, g.metrics);
    } catch (const std::runtime_error& e) {
      throw ScenarioError(e.what());
    }
    if (t.results[k] && t.results[k]->trial != t.mine[k])  // the index merge and tables use
      throw ScenarioError(
          fmt::format("'{}' holds trial {}, expected trial {}; delete it to "
                      "rerun the trial",
                      path, t.results[k]->trial, t.mine[k]));
    if (t.results[k] && is_io_failure(t.results[k]->status)) {
      t.results[k].reset();  // recorded by an rlx that kept I/O failures: run it again
      t.todo.push_back(k);
    } else if (t.results[k]) {
      ++sum.skipped;
      sum.failed += t.results[k]->status != "ok";
    } else {
      t.todo.push_back(k);
    }
  }
  return t;
}

// Runs the trials of `t.todo` on `jobs` threads, each result written as it is done. Returns
// whether a trial was interrupted (Ctrl-C).
bool run_pool(const Grid& g, const SweepManifest& m, const SweepOptions& opt, unsigned jobs,
              ShardTrials& t, Progress& progress) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> interrupted{false};
  // A trial's own failures are results; what escapes run_sweep_trial is an I/O error of the
  // sweep itself (disk full): the first one stops the pool and is rethrown after the join.
  std::atomic<bool> aborted{false};
  std::mutex error_mu;
  std::exception_ptr error;
  auto work_loop = [&]() {
    for (;;) {
      if ((opt.stop_requested && *opt.stop_requested) || aborted) return;
      const std::size_t q = next.fetch_add(1);
      if (q >= t.todo.size()) return;
      const std::size_t k = t.todo[q];
      const std::size_t trial = t.mine[k];
      const std::string dir = opt.out_dir + "/" + m.setting_dir(m.setting_of(trial));
      const std::size_t slot = progress.started();
      std::optional<TrialResult> r = run_sweep_trial(
          g, trial, dir, opt.stop_requested,
          [&progress, slot](double f) { progress.advance(slot, f); }, opt.env_threads,
          opt.tensorboard_dir.empty()
              ? std::string()
              : opt.tensorboard_dir + "/" + m.setting_dir(m.setting_of(trial)));
      if (r) {
        write_trial_result(trial_result_path(dir, m.seed_of(trial)), *r, g.metrics);
      } else {
        interrupted = true;
      }
      progress.finished(slot, r && r->status != "ok", !r);
      t.results[k] = std::move(r);
    }
  };
  auto worker = [&]() {
    try {
      work_loop();
    } catch (...) {
      aborted = true;
      std::lock_guard lock(error_mu);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  progress.close();
  if (error) std::rethrow_exception(error);
  return interrupted;
}

}  // namespace

SweepSummary run_sweep(const Grid& g, const SweepOptions& opt) {
  if (opt.shard_count < 1 || opt.shard_index < 1 || opt.shard_index > opt.shard_count)
    throw ScenarioError(fmt::format("--shard {}/{}: expected K/N with 1 <= K <= N", opt.shard_index,
                                    opt.shard_count));
  const SweepManifest m = make_manifest(g, opt.shard_index, opt.shard_count);
  check_grid_builds(g);
  prepare_directory(g, m, opt);

  SweepSummary sum;
  sum.out_dir = opt.out_dir;
  ShardTrials t = read_shard(g, m, opt, sum);
  unsigned jobs = opt.jobs > 0 ? static_cast<unsigned>(opt.jobs)
                               : std::max(1u, std::thread::hardware_concurrency());
  jobs = std::min<unsigned>(jobs, static_cast<unsigned>(std::max<std::size_t>(1, t.todo.size())));
  if (opt.log)
    *opt.log << fmt::format(
        "sweep {}: {} trials{}, {} to run on {} worker{} -> {}\n", m.name, sum.trials,
        m.shard_count > 1 ? fmt::format(" (shard {}/{})", m.shard_index, m.shard_count) : "",
        t.todo.size(), jobs, jobs == 1 ? "" : "s", opt.out_dir);
  Progress progress(opt, sum.trials, sum.skipped, sum.failed);
  const bool interrupted = run_pool(g, m, opt, jobs, t, progress);

  std::vector<TrialResult> done;
  for (const auto& r : t.results) {
    if (!r) continue;
    done.push_back(*r);
  }
  sum.ran = static_cast<int>(done.size()) - sum.skipped;
  sum.failed = 0;
  for (const auto& r : done) sum.failed += r.status != "ok";
  if (interrupted || done.size() != t.mine.size()) {
    sum.interrupted = true;
    return sum;
  }
  write_sweep_files(opt.out_dir, sweep_files(m, done));
  return sum;
}

}  // namespace rlx
