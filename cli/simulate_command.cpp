#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string_view>

#include "cli/commands.hpp"
#include "cli/run_guarded.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/safetensors.hpp"
#include "core/io/streamed_file.hpp"
#include "results/eval/simulate.hpp"

namespace rlx::cli {

namespace {

// A scripted controller is its own label; a checkpoint runs/sac/seed0/checkpoint.safetensors
// (or its trial directory runs/sac/seed0) is "seed0", or "sac_seed0" when another policy has
// that name.
std::vector<std::string> default_labels(const std::vector<std::string>& policies) {
  namespace fs = std::filesystem;
  const auto& scripted = scripted_policy_names();
  auto is_scripted = [&](const std::string& p) {
    return std::find(scripted.begin(), scripted.end(), p) != scripted.end();
  };
  std::vector<fs::path> files;  // a trial directory stands for its checkpoint
  for (const auto& p : policies) {
    std::error_code ec;
    files.push_back(!is_scripted(p) && fs::is_directory(p, ec)
                        ? (fs::path(p) / "checkpoint.safetensors").lexically_normal()
                        : fs::path(p));
  }
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < policies.size(); ++i) {
    const fs::path dir = files[i].parent_path();
    labels.push_back(is_scripted(policies[i]) || dir.empty() ? files[i].stem().string()
                                                             : dir.filename().string());
  }
  for (std::size_t i = 0; i < labels.size(); ++i)
    for (std::size_t j = 0; j < labels.size(); ++j)
      if (i != j && labels[i] == labels[j] && !is_scripted(policies[i])) {
        const fs::path up = files[i].parent_path().parent_path();
        if (!up.filename().empty()) labels[i] = up.filename().string() + "_" + labels[i];
      }
  return labels;
}

std::string cell(double v, const char* spec = "{:.4g}") {
  return std::isnan(v) ? std::string("-") : fmt::format(fmt::runtime(spec), v);
}

// The summary table on stdout: one row per policy; success (and secure) where the scenario
// judges them.
void print_table(const std::vector<std::string>& labels, const std::vector<SimulateResult>& runs) {
  std::size_t w = 6;
  for (const auto& l : labels) w = std::max(w, l.size());
  const bool success = !runs.empty() && runs.front().success >= 0;
  const bool secure = !runs.empty() && runs.front().secure >= 0;
  auto yes_no = [](int v) { return v > 0 ? "yes" : "no"; };
  std::cout << fmt::format(
      "{:<{}}  {:>10}  {:>5}  {:>10}  {:>11}  {:>10}  {:>10}  {:>10}  {:>10}{}{}\n", "policy", w,
      "return", "steps", "settling/s", "overshoot/%", "rise/s", "IAE", "effort", "peak_input",
      success ? "  success" : "", secure ? "  secure" : "");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SimulateResult& r = runs[i];
    const ControlMetrics& m = r.metrics;
    std::cout << fmt::format(
        "{:<{}}  {:>10.6g}  {:>5}  {:>10}  {:>11}  {:>10}  {:>10}  {:>10}  {:>10}{}{}{}\n",
        labels[i], w, r.total_reward, r.steps, cell(m.settling_time), cell(m.overshoot, "{:.3g}"),
        cell(m.rise_time), cell(m.iae), cell(m.effort), cell(m.peak_input),
        success ? fmt::format("  {:>7}", yes_no(r.success)) : std::string(),
        secure ? fmt::format("  {:>6}", yes_no(r.secure)) : std::string(),
        r.terminated ? "  (terminated)" : "");
  }
}

}  // namespace

int run_simulate(const std::string& file, const std::vector<std::string>& overrides,
                 const SimulateArgs& args) {
  std::vector<std::string> labels = args.labels;
  if (!labels.empty() && labels.size() != args.policies.size()) {
    spdlog::error("--label: {} labels for {} policies; give one per --policy or none",
                  labels.size(), args.policies.size());
    return 2;
  }
  if (labels.empty()) labels = default_labels(args.policies);
  for (std::size_t i = 0; i < labels.size(); ++i)
    for (std::size_t j = i + 1; j < labels.size(); ++j)
      if (labels[i] == labels[j]) {
        spdlog::error("two policies are both labelled '{}'; name them with --label", labels[i]);
        return 2;
      }
  const bool one_file = args.out.size() > 4 && args.out.substr(args.out.size() - 4) == ".csv";
  if (one_file && args.policies.size() > 1) {
    spdlog::error("--out {}: {} policies write one CSV each; give a directory", args.out,
                  args.policies.size());
    return 2;
  }

  // Trajectories stream into their files while each rollout runs (a long rollout is not held
  // in memory); the files are renamed into place once every rollout has run, so bad input
  // (exit 2) writes nothing. A directory this command created is removed again then.
  namespace fs = std::filesystem;
  std::vector<SimulateResult> runs;
  std::vector<std::unique_ptr<StreamedFile>> files;
  std::string units;
  fs::path created;  // the top directory this command created, if any
  auto make_dir = [&](const fs::path& dir) {
    if (dir.empty() || fs::exists(dir)) return;
    fs::path top = dir;
    while (top.has_parent_path() && !top.parent_path().empty() && !fs::exists(top.parent_path()))
      top = top.parent_path();
    fs::create_directories(dir);
    created = top;
  };
  const int input_code = run_guarded(
      "simulate",
      [&] {
        const Scenario s = load_scenario(file, overrides);
        if (!args.out.empty())
          make_dir(one_file ? fs::path(args.out).parent_path() : fs::path(args.out));
        for (std::size_t i = 0; i < args.policies.size(); ++i) {
          SimulateOptions opt;
          opt.policy = args.policies[i];
          opt.stochastic = args.stochastic;
          opt.steps = args.steps;
          opt.seed = args.seed;
          if (!args.out.empty()) {
            files.push_back(std::make_unique<StreamedFile>(
                one_file ? args.out : args.out + "/" + labels[i] + ".csv"));
            StreamedFile* f = files.back().get();
            opt.trajectory_sink = [f](std::string_view text) { f->write(text); };
          }
          runs.push_back(simulate(s, opt));  // every rollout from the same initial state
        }
        units = trajectory_units_csv(s);
        return 0;
      },
      2);
  if (input_code != 0) {
    files.clear();  // removes the temporaries
    std::error_code ec;
    if (!created.empty()) fs::remove_all(created, ec);
    return input_code;
  }
  if (!args.out.empty()) {
    const int write_code = run_guarded(
        "simulate",
        [&] {
          for (auto& f : files) f->commit();
          if (!one_file) {
            write_file_atomic(args.out + "/metrics.csv", simulate_metrics_csv(labels, runs));
            write_file_atomic(args.out + "/units.csv", units);
          }
          return 0;
        },
        2);
    if (write_code != 0) return write_code;
  }
  print_table(labels, runs);
  if (!args.out.empty())
    std::cout << (one_file ? "trajectory in " + args.out
                           : fmt::format("trajectories, metrics.csv and units.csv in {}", args.out))
              << "\n";
  int code = 0;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (!runs[i].failure.empty()) {
      spdlog::error("{}: simulation failed: {}", labels[i], runs[i].failure);
      code = 1;
    }
  return code;
}

}  // namespace rlx::cli
