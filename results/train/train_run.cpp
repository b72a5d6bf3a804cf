#include "results/train/train_run.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>

#include "core/config_error.hpp"
#include "core/io/atomic_file.hpp"
#include "learners/registry.hpp"
#include "results/train/progress_line.hpp"
#include "results/train/run_log.hpp"
#include "results/train/trial_files.hpp"
#include "results/train/trial_marker.hpp"
#include "results/train/trial_resume.hpp"
#include "results/train/update_outputs.hpp"
#include "scenarios/build_env.hpp"

namespace rlx {
namespace {

namespace fs = std::filesystem;

// Longest a log file goes without a progress line while a trial runs.
constexpr double kQuietLogSeconds = 30.0;
// The longest a run_for() call may take: how often Ctrl-C / SIGTERM and the progress line are
// looked at when a step is slow (a2c_meur's 100-epoch fit per 3-step episode made a
// 2,000-step chunk take 100 s). Where a chunk ends changes no result.
constexpr double kChunkSeconds = 1.0;

// "seed 0 (1/3): step 2000/10000 (20%), 5321 steps/s, eval -12.3 +- 4.5 (std over 10
// episodes), ETA 2 s": the ETA covers the seeds still to come at this seed's rate.
std::string progress_text(std::uint64_t seed, const Trainer& t, long budget, long episode_budget,
                          const TrainOptions& opt, int eval_episodes) {
  const double wall = t.wall_seconds();
  const double rate = t.step() / std::max(1e-9, wall);
  std::string eval = "no eval yet";
  if (!t.evals().empty())
    eval = fmt::format("eval {:.1f} +- {:.1f} (std over {} episodes)", t.evals().back().mean_return,
                       t.evals().back().std_return, eval_episodes);
  const double left = static_cast<double>(budget - t.step()) +
                      static_cast<double>(opt.trial_count - opt.trial_number) * budget;
  const double eta = rate > 0 ? left / rate : 0.0;
  const std::string place =
      opt.trial_count > 1 ? fmt::format(" ({}/{})", opt.trial_number, opt.trial_count) : "";
  // An episode budget (train.episodes) ends most runs before the step cap: show both.
  const std::string episodes =
      episode_budget > 0 ? fmt::format(", episode {}/{}", t.episodes().size(), episode_budget) : "";
  return fmt::format("seed {}{}: step {}/{} ({:.0f}%){}, {:.0f} steps/s, {}, ETA {:.0f} s", seed,
                     place, t.step(), budget, 100.0 * t.step() / budget, episodes, rate, eval, eta);
}

}  // namespace

std::unique_ptr<Learner> make_learner(const Scenario& s, const Env& env, int n_envs, Rng& rng) {
  if (s.learner.type.empty())
    throw ScenarioError(s.source_file +
                        ": learner: missing; expected learner: {type: ...} "
                        "(rlx list learners)");
  LearnerContext ctx;
  ctx.obs_dim = env.obs_dim();
  ctx.act_dim = env.n_discrete_actions() > 0 ? 1 : env.act_dim();
  ctx.n_actions = env.n_discrete_actions();
  ctx.n_envs = n_envs;
  ctx.total_steps = s.train.steps;
  ctx.dt = static_cast<float>(env.dt());
  try {
    const LearnerSpec& spec = find_learner(s.learner.type);
    if (n_envs > 1 && !spec.on_policy)
      throw ConfigError("train.n_envs", s.learner.type + " is off-policy: use n_envs 1");
    if (!spec.continuous_actions && ctx.n_actions == 0)
      throw ConfigError("learner.type", s.learner.type +
                                            " needs a discrete action set: add env.actions, e.g. "
                                            "[[-10], [10]]");
    if (spec.continuous_actions && ctx.n_actions > 0)
      throw ConfigError("env.actions",
                        s.learner.type +
                            " acts in a continuous space: remove env.actions or "
                            "choose a discrete learner (dqn, q_learning, sarsa, lspi)");
    return spec.make(s.learner, ctx, rng);
  } catch (const ConfigError& e) {
    throw ScenarioError(s.where(e.key()) + ": " + e.key() + ": " + e.what());
  }
}

TrialOutcome train_trial(const Scenario& scenario, std::uint64_t seed, const TrainOptions& opt) {
  // The trial's own scenario names only its seed, so its config.yaml (and the resume check)
  // does not depend on which other seeds were trained beside it.
  Scenario s = scenario;
  s.train.seeds = {seed};
  TrialOutcome out;
  out.seed = seed;
  out.dir = trial_dir(opt.out_dir, seed);
  const std::string scenario_yaml = scenario_to_yaml(s);
  const std::string ckpt_path = out.dir + "/checkpoint.safetensors";

  std::vector<std::unique_ptr<Env>> envs;
  for (int i = 0; i < s.train.n_envs; ++i) envs.push_back(make_env(s));
  auto eval_env = make_env(s);
  Rng init_rng(Rng::derive_seed(seed, 7));  // network initialisation
  auto learner = make_learner(s, *envs[0], s.train.n_envs, init_rng);
  Trainer trainer(std::move(envs), std::move(eval_env), *learner, s.train, seed);
  trainer.set_env_threads(opt.env_threads);
  trainer.set_updates_every(s.train.updates_every > 0 ? s.train.updates_every
                                                      : find_learner(s.learner.type).updates_every);

  LearnerMetrics restored_last;  // the last update's metrics as the checkpoint recorded them
  if (opt.resume &&
      !resume_trial(s, scenario_yaml, ckpt_path, opt, *learner, trainer, out, restored_last))
    return out;
  auto last_update = [&]() -> const LearnerMetrics& {
    return trainer.last_metrics().values.empty() ? restored_last : trainer.last_metrics();
  };
  // Before the trial's own files: an unwritable --tensorboard leaves nothing behind.
  std::unique_ptr<TensorBoardFeed> tensorboard;
  if (!opt.tensorboard_dir.empty())
    tensorboard = std::make_unique<TensorBoardFeed>(trial_dir(opt.tensorboard_dir, seed), trainer);
  create_directory(out.dir);
  write_file_atomic(out.dir + "/config.yaml", scenario_yaml);
  const auto log = open_run_log(out.dir);
  log_start(*log, s, trainer, seed, ckpt_path);
  std::size_t evals_logged = trainer.evals().size();
  if (tensorboard) log->info("TensorBoard events: {}", tensorboard->path());

  ProgressLine progress(opt.log, opt.tty);
  const long chunk = std::max(1L, std::min(s.train.steps / 100, 20000L));
  long last_logged_decile = trainer.step() * 10 / s.train.steps;
  double last_line_wall = trainer.wall_seconds();
  try {
    while (!trainer.finished()) {
      trainer.run_for(chunk, kChunkSeconds);
      if (trainer.at_new_best())
        write_best_checkpoint(s, out.dir, trainer, *learner, seed, scenario_yaml);
      if (trainer.at_checkpoint() && !trainer.finished())
        write_trial_files(s, out.dir, trainer, *learner, seed, "running", scenario_yaml,
                          last_update());
      // A terminal gets a live line; a log file a line per 10 % of the budget, and one at
      // least every 30 s (a slow learner, or an episode budget far below the step cap).
      const long decile = trainer.step() * 10 / s.train.steps;
      if (opt.tty || decile > last_logged_decile ||
          trainer.wall_seconds() - last_line_wall >= kQuietLogSeconds) {
        progress.update(progress_text(seed, trainer, s.train.steps, s.train.episodes, opt,
                                      s.train.eval.episodes));
        last_line_wall = trainer.wall_seconds();
      }
      last_logged_decile = decile;
      log_evals(*log, trainer, evals_logged);
      evals_logged = trainer.evals().size();
      if (tensorboard) tensorboard->write_new(trainer);
      if (opt.on_progress)
        opt.on_progress(static_cast<double>(trainer.step()) / static_cast<double>(s.train.steps));
      const bool stop = (opt.stop_requested && *opt.stop_requested) ||
                        (opt.stop_after_step > 0 && trainer.step() >= opt.stop_after_step);
      if (stop && !trainer.finished()) {
        out.status = "interrupted";
        progress.message(
            fmt::format("seed {}: interrupted at step {} (checkpointed)", seed, trainer.step()));
        log->warn("interrupted at step {}; checkpointed for --resume", trainer.step());
        break;
      }
    }
    progress.finish(
        progress_text(seed, trainer, s.train.steps, s.train.episodes, opt, s.train.eval.episodes));
  } catch (const IoError&) {
    throw;  // the outputs cannot be written (disk full): no result; --resume retries it
  } catch (const std::filesystem::filesystem_error&) {
    throw;
  } catch (const std::exception& e) {
    // A diverging trial (solver failure, NaN) is recorded as failed; the rest go on.
    out.status = std::string("failed: ") + e.what();
    progress.message(fmt::format("seed {}: {}", seed, out.status));
  }
  log_evals(*log, trainer, evals_logged);
  if (tensorboard) tensorboard->write_new(trainer);
  if (trainer.updates_done() == 0 && out.status == "ok") {
    // PPO with fewer steps than one rollout trains nothing: say so instead of a silent run.
    const std::string why = fmt::format(
        "seed {}: the learner made no update in {} steps, so the policy is its initialisation "
        "(an on-policy learner updates once per rollout of learner.n_steps x train.n_envs "
        "steps; an off-policy one after learner.learning_starts): raise train.steps",
        seed, trainer.step());
    log->warn("{}", why);
    progress.message("warning: " + why);
  }
  // A failed trial's state is mid-update: its last good checkpoint stays the resume point.
  const bool failed = out.status.rfind("failed", 0) == 0;
  write_trial_files(s, out.dir, trainer, *learner, seed, out.status, scenario_yaml, last_update(),
                    !failed);
  if (out.status != "interrupted") {
    write_trial_marker(out.dir, {out.status, trainer.step()});
    log_finish(*log, trainer, out.status);
  }
  out.steps = trainer.step();
  out.wall_s = trainer.wall_seconds();
  if (!trainer.evals().empty()) out.final_eval = trainer.evals().back();
  return out;
}

std::string trial_dir(const std::string& out_dir, std::uint64_t seed) {
  return out_dir + "/seed" + std::to_string(seed);
}

void prepare_train_out(const std::string& out_dir, const std::vector<std::uint64_t>& seeds,
                       bool resume, bool force) {
  std::error_code ec;
  if (fs::exists(out_dir, ec) && !fs::is_directory(out_dir, ec))
    throw IoError("--out '" + out_dir + "' is a file; expected a directory");
  for (auto seed : seeds) {
    const std::string dir = trial_dir(out_dir, seed);
    if (!fs::exists(dir, ec)) continue;
    if (!fs::is_directory(dir, ec))
      throw IoError("'" + dir + "' is a file; expected a trial directory");
    if (force) {
      fs::remove_all(dir, ec);
      if (ec) throw IoError("--force: cannot remove '" + dir + "': " + ec.message());
      continue;
    }
    // A run killed while writing its first file (config.yaml) left only its temporary.
    if (!resume && !fs::is_empty(dir, ec) && holds_only_stale_temporaries(dir))
      remove_stale_temporaries(dir);
    if (!resume && !fs::is_empty(dir, ec))
      throw ScenarioError(
          "'" + dir +
          "' already holds a run; continue it with --resume, start it over with --force (which "
          "deletes it), or choose another --out");
  }
}

}  // namespace rlx
