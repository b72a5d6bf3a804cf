#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/run_guarded.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/safetensors.hpp"
#include "results/simulate.hpp"

namespace rlx::cli {

namespace {

// A scripted controller is its own label; a checkpoint runs/sac/seed0/checkpoint.safetensors
// is "seed0" (its trial directory), or "sac_seed0" when another policy has that name.
std::vector<std::string> default_labels(const std::vector<std::string>& policies) {
  namespace fs = std::filesystem;
  const auto& scripted = scripted_policy_names();
  auto is_scripted = [&](const std::string& p) {
    return std::find(scripted.begin(), scripted.end(), p) != scripted.end();
  };
  std::vector<std::string> labels;
  for (const auto& p : policies) {
    const fs::path dir = fs::path(p).parent_path();
    labels.push_back(is_scripted(p) || dir.empty() ? fs::path(p).stem().string()
                                                   : dir.filename().string());
  }
  for (std::size_t i = 0; i < labels.size(); ++i)
    for (std::size_t j = 0; j < labels.size(); ++j)
      if (i != j && labels[i] == labels[j] && !is_scripted(policies[i])) {
        const fs::path up = fs::path(policies[i]).parent_path().parent_path();
        if (!up.filename().empty()) labels[i] = up.filename().string() + "_" + labels[i];
      }
  return labels;
}

std::string cell(double v, const char* spec = "{:.4g}") {
  return std::isnan(v) ? std::string("-") : fmt::format(fmt::runtime(spec), v);
}

// The summary table on stdout: one row per policy.
void print_table(const std::vector<std::string>& labels, const std::vector<SimulateResult>& runs) {
  std::size_t w = 6;
  for (const auto& l : labels) w = std::max(w, l.size());
  std::cout << fmt::format(
      "{:<{}}  {:>10}  {:>5}  {:>10}  {:>11}  {:>10}  {:>10}  {:>10}  {:>10}\n", "policy", w,
      "return", "steps", "settling/s", "overshoot/%", "rise/s", "IAE", "effort", "peak_input");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SimulateResult& r = runs[i];
    const ControlMetrics& m = r.metrics;
    std::cout << fmt::format(
        "{:<{}}  {:>10.6g}  {:>5}  {:>10}  {:>11}  {:>10}  {:>10}  {:>10}  {:>10}{}\n", labels[i],
        w, r.total_reward, r.steps, cell(m.settling_time), cell(m.overshoot, "{:.3g}"),
        cell(m.rise_time), cell(m.iae), cell(m.effort), cell(m.peak_input),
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

  std::vector<SimulateResult> runs;
  std::string units;
  const int input_code = run_guarded(
      "simulate",
      [&] {
        const Scenario s = load_scenario(file, overrides);
        for (const auto& p : args.policies) {
          SimulateOptions opt;
          opt.policy = p;
          opt.stochastic = args.stochastic;
          opt.steps = args.steps;
          opt.seed = args.seed;
          runs.push_back(simulate(s, opt));  // every rollout from the same initial state
        }
        units = trajectory_units_csv(s);
        return 0;
      },
      2);
  if (input_code != 0) return input_code;
  if (!args.out.empty()) {
    const int write_code = run_guarded(
        "simulate",
        [&] {
          if (one_file) {
            write_file_atomic(args.out, runs[0].csv);
          } else {
            std::filesystem::create_directories(args.out);
            for (std::size_t i = 0; i < runs.size(); ++i)
              write_file_atomic(args.out + "/" + labels[i] + ".csv", runs[i].csv);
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
