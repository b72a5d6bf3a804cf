#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "cli/commands.hpp"
#include "cli/run_guarded.hpp"
#include "core/io/safetensors.hpp"
#include "results/export/export_run.hpp"
#include "scenarios/scenario.hpp"

namespace rlx::cli {
namespace {

// "1 input", "3 observations".
std::string counted(std::size_t n, const std::string& noun) {
  return fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s");
}

}  // namespace

int run_export(const std::string& checkpoint, const std::string& format, const std::string& out,
               const std::string& name) {
  ExportOutcome r;
  const int code = run_guarded(
      "export",
      [&] {  // CheckpointError, ScenarioError, ExportError
        ExportOptions opt;
        opt.format = format;
        opt.out_dir = out;
        opt.prefix = name;
        r = export_policy(checkpoint, opt);
        return 0;
      },
      2);
  if (code != 0) return code;
  const PolicyGraph& g = r.policy.graph;
  std::cout << fmt::format("{} ({} after {} steps): {} -> {}, {}, {} head", r.policy.scenario_name,
                           r.policy.learner, r.policy.trained_steps,
                           counted(r.policy.obs_names.size(), "observation"),
                           counted(r.policy.inputs.size(), "input"),
                           counted(g.layers.size(), "layer"), to_string(g.head));
  for (const auto& f : r.files) std::cout << (&f == &r.files.front() ? "; wrote " : ", ") << f;
  std::cout << "\n";
  return 0;
}

}  // namespace rlx::cli
