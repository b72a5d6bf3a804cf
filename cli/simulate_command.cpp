#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "cli/commands.hpp"
#include "core/io/atomic_file.hpp"
#include "results/simulate.hpp"

namespace rlx::cli {

int run_simulate(const std::string& file, const std::vector<std::string>& overrides,
                 const std::string& policy, long steps, unsigned long long seed,
                 const std::string& out) {
  SimulateResult r;
  try {
    const Scenario s = load_scenario(file, overrides);
    SimulateOptions opt;
    opt.policy = policy;
    opt.steps = steps;
    opt.seed = seed;
    r = simulate(s, opt);
  } catch (const ScenarioError& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  if (!out.empty()) {
    try {
      write_file_atomic(out, r.csv);
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      return 2;
    }
  }
  std::cout << fmt::format("{} steps, return {:.6g}{}", r.steps, r.total_reward,
                           r.terminated ? ", terminated" : "");
  std::cout << ", final state [";
  for (std::size_t i = 0; i < r.final_state.size(); ++i)
    std::cout << (i ? ", " : "") << fmt::format("{:.6g}", r.final_state[i]);
  std::cout << "]" << (out.empty() ? "" : ", trajectory in " + out) << "\n";
  if (!r.failure.empty()) {
    spdlog::error("simulation failed: {}", r.failure);
    return 1;
  }
  return 0;
}

}  // namespace rlx::cli
