#include "results/train/trial_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"
#include "core/io/safetensors.hpp"
#include "results/checkpoint/checkpoint_format.hpp"
#include "results/table/csv.hpp"
#include "results/train/update_outputs.hpp"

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

}  // namespace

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

void write_best_checkpoint(const Scenario& s, const std::string& dir, const Trainer& trainer,
                           const Learner& learner, std::uint64_t seed,
                           const std::string& scenario_yaml) {
  TensorStore store = checkpoint_store(s, trainer, learner, seed, scenario_yaml, "[]");
  store.metadata()["rlx.best_eval_step"] = std::to_string(trainer.evals().back().steps);
  store.metadata()["rlx.best_eval_mean_return"] =
      fmt::format("{}", trainer.evals().back().mean_return);
  save_safetensors(dir + "/checkpoint_best.safetensors", store);
}

void write_trial_files(const Scenario& s, const std::string& dir, const Trainer& trainer,
                       const Learner& learner, std::uint64_t seed, const std::string& status,
                       const std::string& scenario_yaml, const LearnerMetrics& last,
                       bool with_checkpoint) {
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

}  // namespace rlx
