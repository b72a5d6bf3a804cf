// The `train:` section: counts are whole numbers; a fractional value is refused with the
// key's location, never truncated.
#include <catch2/catch.hpp>

#include "scenarios/scenario.hpp"

using namespace rlx;

namespace {

const char* const kPendulum = R"(name: pend
plant: {type: pendulum}
env: {max_steps: 10}
)";

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    load_scenario_text(kPendulum, "pend.yaml", overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("train counts reject fractional values", "[unit][loader]") {
  for (const std::string key :
       {"train.steps", "train.episodes", "train.checkpoint_every", "train.eval.every"}) {
    INFO(key);
    const std::string msg = error_of({key + "=1.5"});
    CHECK_THAT(msg, Catch::Contains("1.5 is not a whole number"));
    CHECK_THAT(msg, Catch::Contains(key));
  }
  const Scenario s = load_scenario_text(kPendulum, "pend.yaml", {"train.steps=2000"});
  CHECK(s.train.steps == 2000);
}
