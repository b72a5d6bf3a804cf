#include "results/sweep/sweep_trial.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"
#include "core/io/bounded_read.hpp"
#include "results/eval/eval_run.hpp"
#include "results/train/train_run.hpp"

namespace rlx {
namespace {

double eval_field(const nlohmann::json& e, const std::string& field) {
  if (!e.contains(field)) return std::nan("");  // e.g. success_rate without success_if
  return e.at(field).get<double>();
}

double training_metric(const MetricSpec& m, const nlohmann::json& summary) {
  switch (m.source) {
    case MetricSpec::Source::final_eval:
      return summary.contains("final_eval") ? eval_field(summary["final_eval"], m.field)
                                            : std::nan("");
    case MetricSpec::Source::best_eval:
      return summary.contains("best_eval") ? eval_field(summary["best_eval"], m.field)
                                           : std::nan("");
    case MetricSpec::Source::training: {
      // Stop-rule fields are absent without train.stop_when and null until it is met.
      const auto it = summary.find(m.field);
      return it == summary.end() || it->is_null() ? std::nan("") : it->get<double>();
    }
    case MetricSpec::Source::last_update: {
      const auto lu = summary.find("last_update");
      if (lu == summary.end() || !lu->is_object()) return std::nan("");
      const auto it = lu->find(m.field);
      return it == lu->end() || !it->is_number() ? std::nan("") : it->get<double>();
    }
    case MetricSpec::Source::evaluate:
      break;
  }
  return std::nan("");
}

double evaluation_metric(const MetricSpec& m, const EvalOutcome& r) {
  if (m.field == "mean_return") return r.mean_return;
  if (m.field == "std_return") return r.std_return;
  if (m.field == "success_rate") return r.success_rate >= 0 ? r.success_rate : std::nan("");
  if (m.field == "mean_length") return r.mean_length;
  if (m.field == "mean_final_error") return r.has_error ? r.mean_final_error : std::nan("");
  if (m.field == "mean_sq_final_error") return r.has_error ? r.mean_sq_final_error : std::nan("");
  if (m.field == "rms_final_error") return r.has_error ? r.rms_final_error : std::nan("");
  if (m.field == "mean_steps_to_goal") return r.mean_steps_to_goal;
  if (m.field == "mean_steps_to_goal_reached") return r.mean_steps_to_goal_reached;
  const auto& names = ControlMetrics::names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (m.field == "mean_" + names[i]) return r.control.mean[i];
  return std::nan("");
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

std::string trial_result_path(const std::string& setting_dir, std::uint64_t seed) {
  return setting_dir + "/seed" + std::to_string(seed) + "/result.json";
}

std::optional<TrialResult> run_sweep_trial(const Grid& g, std::size_t trial,
                                           const std::string& setting_dir,
                                           const volatile int* stop_requested,
                                           std::function<void(double)> on_progress, int env_threads,
                                           const std::string& tensorboard_dir) {
  const GridSetting& setting = g.settings[trial / g.seeds.size()];
  const std::uint64_t seed = g.seeds[trial % g.seeds.size()];
  TrialResult r;
  r.trial = trial;
  r.values.assign(g.metrics.size(), std::nullopt);
  try {
    TrainOptions opt;
    opt.out_dir = setting_dir;
    opt.resume = true;  // a checkpoint here is this trial's own (the sweep hash matched)
    opt.stop_requested = stop_requested;
    opt.on_progress = std::move(on_progress);
    opt.env_threads = env_threads;
    opt.tensorboard_dir = tensorboard_dir;
    const TrialOutcome t = train_trial(setting.scenario, seed, opt);
    if (t.status == "interrupted") return std::nullopt;
    const nlohmann::json summary = nlohmann::json::parse(
        read_file_bounded(t.dir + "/summary.json", kMaxRunFileBytes, "run-file"));
    r.wall_s = summary.at("wall_s").get<double>();
    if (t.status != "ok") {
      r.status = one_line(t.status);
      return r;
    }
    for (std::size_t i = 0; i < g.metrics.size(); ++i) {
      const MetricSpec& m = g.metrics[i];
      double v;
      if (m.source == MetricSpec::Source::evaluate) {
        EvalOptions eo;
        eo.episodes = m.episodes;
        eo.seed = m.eval_seed;
        eo.overrides = m.overrides;
        v = evaluation_metric(m, evaluate_checkpoint(t.dir + "/checkpoint.safetensors", eo));
      } else {
        v = training_metric(m, summary);
      }
      // Undefined (no success_if, no evaluation) stays an empty cell; infinite is divergence.
      if (std::isinf(v)) throw std::runtime_error("metric " + m.name + " is infinite");
      if (!std::isnan(v)) r.values[i] = v;
    }
  } catch (const IoError&) {
    // The trial's files cannot be written (disk full): no result of the trial. It stops the
    // sweep (exit 2), and --resume runs the trial again once there is space.
    throw;
  } catch (const std::filesystem::filesystem_error&) {
    throw;
  } catch (const std::exception& e) {
    r.status = "failed: " + one_line(e.what());
    r.values.assign(g.metrics.size(), std::nullopt);
  }
  return r;
}

void write_trial_result(const std::string& path, const TrialResult& r,
                        const std::vector<MetricSpec>& metrics) {
  nlohmann::json j = {{"trial", r.trial}, {"status", r.status}, {"wall_s", r.wall_s}};
  nlohmann::json values = nlohmann::json::object();
  for (std::size_t i = 0; i < metrics.size(); ++i)
    values[metrics[i].name] = r.values[i] ? nlohmann::json(*r.values[i]) : nlohmann::json();
  j["metrics"] = values;
  create_directory(std::filesystem::path(path).parent_path().string());
  write_file_atomic(path, j.dump(2) + "\n");
}

std::optional<TrialResult> read_trial_result(const std::string& path,
                                             const std::vector<MetricSpec>& metrics) {
  if (!std::ifstream(path)) return std::nullopt;
  try {
    const nlohmann::json j =
        nlohmann::json::parse(read_file_bounded(path, kMaxRunFileBytes, "run-file"));
    TrialResult r;
    r.trial = j.at("trial").get<std::size_t>();
    r.status = j.at("status").get<std::string>();
    r.wall_s = j.at("wall_s").get<double>();
    for (const auto& m : metrics) {
      const auto& v = j.at("metrics").at(m.name);
      r.values.push_back(v.is_null() ? std::nullopt : std::optional<double>(v.get<double>()));
    }
    return r;
  } catch (const std::exception& e) {
    throw std::runtime_error("'" + path + "' is not a trial result (" + e.what() +
                             "); delete it to rerun the trial");
  }
}

}  // namespace rlx
