#include "results/train/trial_resume.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "core/config_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/bounded_read.hpp"
#include "core/io/safetensors.hpp"
#include "results/checkpoint/checkpoint_format.hpp"
#include "results/train/trial_files.hpp"
#include "results/train/trial_marker.hpp"
#include "scenarios/yaml_diff.hpp"

namespace rlx {
namespace {

namespace fs = std::filesystem;

// A trial's config.yaml, bounded as every run file is.
std::string read_text(const std::string& path) {
  return read_file_bounded(path, kMaxRunFileBytes, "run-file");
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

}  // namespace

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

}  // namespace rlx
