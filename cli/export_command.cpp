#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "cli/commands.hpp"
#include "cli/run_guarded.hpp"
#include "core/io/safetensors.hpp"
#include "results/export_run.hpp"
#include "scenarios/scenario.hpp"

namespace rlx::cli {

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
  std::cout << fmt::format(
      "{} ({} after {} steps): {} observations -> {} inputs, {} layers, {} head",
      r.policy.scenario_name, r.policy.learner, r.policy.trained_steps, r.policy.obs_names.size(),
      r.policy.inputs.size(), g.layers.size(), to_string(g.head));
  for (const auto& f : r.files) std::cout << (&f == &r.files.front() ? "; wrote " : ", ") << f;
  std::cout << "\n";
  return 0;
}

}  // namespace rlx::cli
