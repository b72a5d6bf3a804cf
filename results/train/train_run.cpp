#include "results/train/train_run.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "core/config_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/bounded_read.hpp"
#include "core/io/safetensors.hpp"
#include "learners/registry.hpp"
#include "results/checkpoint/checkpoint_format.hpp"
#include "results/table/csv.hpp"
#include "results/train/progress_line.hpp"
#include "results/train/run_log.hpp"
#include "results/train/trial_marker.hpp"
#include "results/train/update_outputs.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/yaml_diff.hpp"

namespace rlx {
namespace {

namespace fs = std::filesystem;

std::string episodes_csv(const std::vector<EpisodeRecord>& eps, bool has_success) {
  CsvWriter csv({"episode", "steps", "return", "length", "success"});
  for (const auto& e : eps) {
    csv.add(e.episode).add(e.steps).add(e.ret).add(e.length);
    has_success ? csv.add(static_cast<long>(e.success)) : csv.add(std::string());
    csv.end_row();
  }
  return csv.text();
}

std::string timing_csv(const std::vector<EpisodeRecord>& eps) {
  CsvWriter csv({"episode", "steps", "wall_s"});
  for (const auto& e : eps) {
    csv.add(e.episode).add(e.steps).add(e.wall_s);
    csv.end_row();
  }
  return csv.text();
}

std::string evals_csv(const std::vector<EvalRecord>& evs) {
  CsvWriter csv({"steps", "mean_return", "std_return", "success_rate", "mean_length"});
  for (const auto& e : evs) {
    csv.add(e.steps).add(e.mean_return).add(e.std_return);
    e.success_rate < 0 ? csv.add(std::string()) : csv.add(e.success_rate);
    csv.add(e.mean_length);
    csv.end_row();
  }
  return csv.text();
}

nlohmann::json eval_json(const EvalRecord& e) {
  nlohmann::json j = {{"steps", e.steps},
                      {"mean_return", e.mean_return},
                      {"std_return", e.std_return},
                      {"mean_length", e.mean_length}};
  if (e.success_rate >= 0) j["success_rate"] = e.success_rate;
  return j;
}

// One row per recorded epoch, the learner's columns (dqn_continuous: train_step, epoch,
// window, loss, val_loss).
std::string fit_curves_csv(const FitCurves& c) {
  CsvWriter csv(c.columns);
  const std::size_t w = c.columns.size();
  for (std::size_t i = 0; i + w <= c.values.size(); i += w) {
    for (std::size_t k = 0; k < w; ++k) csv.add(c.values[i + k]);
    csv.end_row();
  }
  return csv.text();
}

// Reads timing.csv back (resume): wall seconds per episode (none when the file is missing).
std::vector<double> read_timing(const std::string& path) {
  std::vector<double> out;
  if (!fs::exists(path)) return out;
  const CsvTable t = read_csv_file(path);
  const auto col = std::find(t.header.begin(), t.header.end(), "wall_s");
  if (col == t.header.end()) throw std::runtime_error(path + ": no wall_s column");
  const auto i = static_cast<std::size_t>(col - t.header.begin());
  for (const auto& row : t.rows) out.push_back(std::strtod(row[i].c_str(), nullptr));
  return out;
}

// One commit of a trial's files, each atomic, in this order: the checkpoint (unless
// `with_checkpoint` is false: a failed trial keeps its last good one, which is no state to
// continue from), summary.json, then the CSVs. A kill between two of them leaves files that
// disagree; they are never read as a result, because a trial is finished only once its
// completion marker, written after the last commit, is on disk (write_completion_marker), and
// --resume rewrites them all from the checkpoint otherwise.
std::string read_text(const std::string& path) {
  return read_file_bounded(path, kMaxRunFileBytes, "run-file");
}

// A checkpoint: the learner's and the trainer's state, with the scenario and run metadata.
TensorStore checkpoint_store(const Scenario& s, const Trainer& trainer, const Learner& learner,
                             std::uint64_t seed, const std::string& scenario_yaml,
                             const std::string& last_update_pairs) {
  TensorStore store;
  learner.save(store);
  trainer.save(store);
  stamp_checkpoint_format(store);
  store.metadata()["rlx.version"] = RLX_VERSION;
  store.metadata()["rlx.scenario"] = scenario_yaml;
  store.metadata()["rlx.learner"] = s.learner.type;
  store.metadata()["rlx.seed"] = std::to_string(seed);
  store.metadata()["rlx.step"] = std::to_string(trainer.step());
  // Not the trainer's state, but summary.json reports it: a commit rewritten from this
  // checkpoint (--resume after a kill before the marker) must say the same.
  store.metadata()["rlx.last_update"] = last_update_pairs;
  return store;
}

// train.keep_best: the agent of the evaluation that just beat every earlier one, as a
// checkpoint `rlx eval` and `rlx simulate` read (its step and mean return in the metadata).
// Written before training goes on, so a kill can lose it only together with that evaluation,
// which --resume then repeats.
void write_best_checkpoint(const Scenario& s, const std::string& dir, const Trainer& trainer,
                           const Learner& learner, std::uint64_t seed,
                           const std::string& scenario_yaml) {
  TensorStore store = checkpoint_store(s, trainer, learner, seed, scenario_yaml, "[]");
  store.metadata()["rlx.best_eval_step"] = std::to_string(trainer.evals().back().steps);
  store.metadata()["rlx.best_eval_mean_return"] =
      fmt::format("{}", trainer.evals().back().mean_return);
  save_safetensors(dir + "/checkpoint_best.safetensors", store);
}

void write_outputs(const Scenario& s, const std::string& dir, const Trainer& trainer,
                   const Learner& learner, std::uint64_t seed, const std::string& status,
                   const std::string& scenario_yaml, const LearnerMetrics& last,
                   bool with_checkpoint = true) {
  // The learner's losses etc. from its last update (e.g. dqn_continuous's validation loss).
  nlohmann::json last_update = nlohmann::json::object();
  nlohmann::json last_pairs = nlohmann::json::array();  // in order, for the checkpoint
  for (const auto& [k, v] : last.values) {
    last_update[k] = v;
    last_pairs.push_back({k, v});
  }
  if (with_checkpoint)
    save_safetensors(dir + "/checkpoint.safetensors",
                     checkpoint_store(s, trainer, learner, seed, scenario_yaml, last_pairs.dump()));

  // Trials to the first success and to ten in a row (000's stand-up: "within 750 trials"),
  // 1-based training episodes; null while not reached.
  long successful = 0, run = 0;
  nlohmann::json first_success = nullptr, streak10 = nullptr;
  for (const auto& e : trainer.episodes()) {
    successful += e.success ? 1 : 0;
    run = e.success ? run + 1 : 0;
    if (e.success && first_success.is_null()) first_success = e.episode;
    if (run == 10 && streak10.is_null()) streak10 = e.episode;
  }
  nlohmann::json summary = {
      {"scenario", s.name},
      {"learner", s.learner.type},
      {"seed", seed},
      {"status", status},
      {"steps", trainer.step()},
      {"budget", s.train.steps},
      {"episodes", trainer.episodes().size()},
      {"updates", trainer.updates_done()},
      {"successful_episodes", successful},
      {"first_success_episode", first_success},
      {"streak10_episode", streak10},
      {"wall_s", trainer.wall_seconds()},
      {"steps_per_s", trainer.step() / std::max(1e-9, trainer.wall_seconds())},
      {"time_split_s",
       {{"act", trainer.timings().act_s},
        {"env", trainer.timings().env_s},
        {"update", trainer.timings().update_s},
        {"eval", trainer.timings().eval_s}}}};
  summary["last_update"] = last_update;
  // train.stop_when (Fig. 3.4 of 001): null while not met; time_to_threshold is wall clock.
  if (s.train.stop_when.active()) {
    const bool hit = trainer.threshold_reached();
    summary["threshold_reached"] = hit ? 1 : 0;
    summary["steps_to_threshold"] = hit ? nlohmann::json(trainer.steps_to_threshold()) : nullptr;
    summary["time_to_threshold"] = hit ? nlohmann::json(trainer.time_to_threshold()) : nullptr;
  }
  if (!trainer.evals().empty()) {
    summary["final_eval"] = eval_json(trainer.evals().back());
    const EvalRecord* best = &trainer.evals().front();
    for (const auto& e : trainer.evals())
      if (e.mean_return > best->mean_return) best = &e;
    summary["best_eval"] = eval_json(*best);
  }
  write_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");

  const bool has_success = !s.env.success_if.empty();
  write_file_atomic(dir + "/episodes.csv", episodes_csv(trainer.episodes(), has_success));
  write_file_atomic(dir + "/timing.csv", timing_csv(trainer.episodes()));
  write_file_atomic(dir + "/evals.csv", evals_csv(trainer.evals()));
  write_file_atomic(dir + "/updates.csv", updates_csv(trainer.update_log()));
  if (const FitCurves* curves = learner.fit_curves())
    write_file_atomic(dir + "/fit_curves.csv", fit_curves_csv(*curves));
}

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

// Evaluations not yet in run.log, from index `from`.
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

// Refuses to continue a checkpoint written for another scenario, naming the first key that
// differs. Only train.steps may change: raising it extends a run (finished or not).
void check_resume_scenario(const TensorStore& store, const std::string& ckpt_path,
                           const Scenario& s, const std::string& scenario_yaml) {
  if (stores_scenario(store, scenario_yaml)) return;
  const auto it = store.metadata().find("rlx.scenario");
  std::string detail = "(or other --set values)";
  if (it != store.metadata().end()) {
    try {
      Scenario same_budget = s;
      same_budget.train.steps = stored_scenario(store, ckpt_path).train.steps;
      if (stores_scenario(store, scenario_to_yaml(same_budget))) return;
    } catch (const ScenarioError&) {  // a stored scenario this rlx no longer reads: differs
    }
    if (const auto d = first_yaml_difference(it->second, scenario_yaml))
      detail = fmt::format("({} is {} in the checkpoint, {} now)", d->key, d->first, d->second);
  }
  throw ScenarioError(ckpt_path +
                      ": --resume: the checkpoint was written by a different scenario " + detail +
                      "; refusing to mix them (only train.steps may change, to extend a run). "
                      "Use another --out, or --force to start over.");
}

// Loads a trial's checkpoint for --resume: the scenario must be the one asked for; the
// wall clock continues from timing.csv / summary.json.
LearnerMetrics restore_trial(const std::string& ckpt_path, const std::string& dir,
                             const Scenario& s, const std::string& scenario_yaml, Learner& learner,
                             Trainer& trainer) {
  const TensorStore store = load_safetensors(ckpt_path);
  checkpoint_format(store, ckpt_path);
  check_resume_scenario(store, ckpt_path, s, scenario_yaml);
  try {  // a tensor of another shape or a damaged count: a checkpoint error naming it
    learner.load(store);
    trainer.load(store);
  } catch (const std::exception& e) {
    throw CheckpointError("'" + ckpt_path + "': " + e.what());
  }
  if (trainer.step() > s.train.steps)
    throw ScenarioError(fmt::format(
        "{}: --resume: train.steps {} is below the step the checkpoint reached ({}); expected "
        "train.steps >= {}",
        ckpt_path, s.train.steps, trainer.step(), trainer.step()));
  std::vector<double> walls;  // wall-clock only: a damaged timing.csv costs the times, no more
  double elapsed = 0.0;
  try {
    walls = read_timing(dir + "/timing.csv");
    if (!walls.empty()) elapsed = walls.back();
    const std::string sj = read_file_bounded(dir + "/summary.json", kMaxRunFileBytes, "run-file");
    elapsed = std::max(elapsed, nlohmann::json::parse(sj).value("wall_s", elapsed));
  } catch (const std::exception&) {
  }
  trainer.restore_wall(walls, elapsed);
  LearnerMetrics last;
  if (const auto it = store.metadata().find("rlx.last_update"); it != store.metadata().end()) {
    try {
      for (const auto& p : nlohmann::json::parse(it->second))
        last.set(p.at(0).get<std::string>(), p.at(1).get<double>());
    } catch (const std::exception& e) {
      throw CheckpointError("'" + ckpt_path + "': rlx.last_update: " + e.what());
    }
  }
  return last;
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

namespace {

// What --resume finds in a trial directory: nothing to do (a completion marker: the trial
// ended, `out` says how), or a trainer to continue (possibly already at its budget, when a
// kill came between the final checkpoint and the marker: the commit is then written again).
bool resume_trial(const Scenario& s, const std::string& scenario_yaml, const std::string& ckpt_path,
                  const TrainOptions& opt, Learner& learner, Trainer& trainer, TrialOutcome& out,
                  LearnerMetrics& last) {
  if (const int n = remove_stale_temporaries(out.dir); n > 0)
    spdlog::info("{}: removed {} temporary file{} a killed run left", out.dir, n,
                 n == 1 ? "" : "s");
  const std::optional<TrialMarker> done = read_trial_marker(out.dir);
  const bool have_checkpoint = fs::exists(ckpt_path);
  if (have_checkpoint) {
    last = restore_trial(ckpt_path, out.dir, s, scenario_yaml, learner, trainer);
  } else if (done && fs::exists(out.dir + "/config.yaml")) {  // failed before a checkpoint
    const std::string written = read_text(out.dir + "/config.yaml");
    if (const auto d = first_yaml_difference(written, scenario_yaml))
      throw ScenarioError(fmt::format(
          "{}/config.yaml: --resume: the trial was run with a different scenario ({} is {} "
          "there, {} now); use another --out, or --force to start over",
          out.dir, d->key, d->first, d->second));
  }
  if (done) {
    // A finished trial continues only to extend it: train.steps raised past its end.
    const bool extend = done->status == "ok" && have_checkpoint && !trainer.finished();
    if (!extend) {
      out.skipped = true;
      out.status = done->status;
      out.steps = have_checkpoint ? trainer.step() : done->steps;
      if (!trainer.evals().empty()) out.final_eval = trainer.evals().back();
      return false;
    }
    remove_file_durably(trial_marker_path(out.dir));  // before anything of the extension
    if (opt.log)
      *opt.log << "seed " << out.seed << ": extending from step " << trainer.step() << " to "
               << s.train.steps << "\n";
  } else if (have_checkpoint && opt.log) {
    *opt.log << "seed " << out.seed << ": resuming at step " << trainer.step() << "\n";
  }
  return true;
}

}  // namespace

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
        write_outputs(s, out.dir, trainer, *learner, seed, "running", scenario_yaml, last_update());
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
  write_outputs(s, out.dir, trainer, *learner, seed, out.status, scenario_yaml, last_update(),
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
