// Fuzz target: scenario YAML text -> validated scenario, what `rlx validate SCENARIO` does
// (load, build the env with every formula, the metric recorder and the learner). Expected
// errors: ScenarioError and ConfigError (bad input, exit 2 with file:line:col); anything
// else, a sanitizer report, a hang or over 1 GB is a finding.
#include "core/config_error.hpp"
#include "core/random/rng.hpp"
#include "fuzz/fuzz_support.hpp"
#include "results/train/train_run.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  rlx::fuzz::silence();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const rlx::Scenario s = rlx::load_scenario_text(rlx::fuzz::as_text(data, size), "fuzz.yaml");
    auto env = rlx::make_env(s);
    rlx::make_metric_recorder(s, *env);
    if (!s.learner.type.empty()) {
      rlx::Rng rng(0);
      rlx::make_learner(s, *env, s.train.n_envs, rng);
    }
  } catch (const rlx::ScenarioError&) {
  } catch (const rlx::ConfigError&) {
  }
  return 0;
}
