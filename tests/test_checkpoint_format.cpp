// Checkpoint formats: format 2 is stamped; an unmarked (format 1) checkpoint whose stored
// scenario spells defaults differently still counts as the same scenario for --resume; a
// format this rlx cannot read is refused naming it.
#include <catch2/catch.hpp>

#include "core/io/safetensors.hpp"
#include "results/checkpoint/checkpoint_format.hpp"

using namespace rlx;

namespace {

const char* const kScenario = R"(name: pend
plant: {type: pendulum}
env: {max_steps: 10}
learner: {type: sac}
)";

}  // namespace

TEST_CASE("checkpoint formats: stamp, format 1 spelling, unknown format", "[unit][checkpoint]") {
  const std::string yaml = scenario_to_yaml(load_scenario_text(kScenario, "pend.yaml"));
  TensorStore store;
  stamp_checkpoint_format(store);
  CHECK(store.metadata().at("rlx.format") == std::to_string(kCheckpointFormat));
  CHECK(checkpoint_format(store, "c.safetensors") == kCheckpointFormat);

  // A format-2 checkpoint must hold the very text.
  std::string respelled = yaml;
  const auto at = respelled.find("learning_rate: ");
  REQUIRE(at != std::string::npos);
  const auto end = respelled.find('\n', at);
  respelled.replace(at, end - at, "learning_rate: 0.0003");  // the same default, respelled
  REQUIRE(respelled != yaml);
  store.metadata()["rlx.scenario"] = respelled;
  CHECK_FALSE(stores_scenario(store, yaml));

  // Unmarked: format 1, compared by what the text means.
  store.metadata().erase("rlx.format");
  CHECK(checkpoint_format(store, "c.safetensors") == 1);
  CHECK(stores_scenario(store, yaml));
  CHECK(stored_scenario(store, "c.safetensors").learner.type == "sac");
  store.metadata()["rlx.scenario"] = yaml + "\n# another\n";  // comments do not matter
  CHECK(stores_scenario(store, yaml));

  // A stored option this version refuses: the message names the format.
  store.metadata()["rlx.scenario"] = std::string(kScenario) + "train: {steps: 1.5}\n";
  CHECK_THROWS_WITH(stored_scenario(store, "c.safetensors"), Catch::Contains("format 1"));

  store.metadata()["rlx.format"] = "99";
  CHECK_THROWS_AS(checkpoint_format(store, "c.safetensors"), CheckpointError);
  CHECK_THROWS_WITH(checkpoint_format(store, "c.safetensors"), Catch::Contains("format '99'"));
}
