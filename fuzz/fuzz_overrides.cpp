// Fuzz target: --set parsing. Each line of the input is one "dotted.key=value" override,
// applied to a shipped scenario (cartpole/balance.yaml: nested maps, lists and formulas to
// address) and validated as `rlx validate --set ...` does. Expected errors: ScenarioError
// and ConfigError.
#include "core/config_error.hpp"
#include "fuzz/fuzz_support.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"

namespace {
const char* const kBase = "scenarios/cartpole/balance.yaml";
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  rlx::fuzz::silence();
  rlx::fuzz::shipped_scenarios();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> overrides = rlx::fuzz::lines_of(rlx::fuzz::as_text(data, size));
  try {
    const rlx::Scenario s =
        rlx::load_scenario_text(rlx::fuzz::shipped_scenarios().at(kBase), kBase, overrides);
    auto env = rlx::make_env(s);
    rlx::make_metric_recorder(s, *env);
  } catch (const rlx::ScenarioError&) {
  } catch (const rlx::ConfigError&) {
  }
  return 0;
}
