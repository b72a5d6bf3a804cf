// describe_grid_change: the phrase of a refused `rlx sweep --resume` names what was edited.
#include <catch2/catch.hpp>

#include "results/sweep/grid_change.hpp"

using namespace rlx;

namespace {

SweepManifest manifest() {
  SweepManifest m;
  m.keys = {"learner.learning_rate"};
  m.settings = {{"0.1"}, {"0.5"}};
  m.seeds = {0, 1, 2};
  m.metrics = {{"eval.mean_return", false}};
  return m;
}

}  // namespace

TEST_CASE("describe_grid_change names the keys, a setting's value, the seeds or the metrics",
          "[unit][sweep]") {
  const Grid no_trials;  // nothing on disk to compare scenarios with
  SweepManifest now = manifest();
  now.keys = {"learner.gamma"};
  CHECK(describe_grid_change(manifest(), now, no_trials, "/nonexistent") ==
        "the grid varies [learner.learning_rate] in the sweep, [learner.gamma] now");

  now = manifest();
  now.settings[1] = {"0.4"};
  CHECK(describe_grid_change(manifest(), now, no_trials, "/nonexistent") ==
        "setting 1 has learner.learning_rate = 0.5 in the sweep, 0.4 now");

  now = manifest();
  now.settings.push_back({"0.9"});
  CHECK(describe_grid_change(manifest(), now, no_trials, "/nonexistent") ==
        "the sweep has 2 settings, the grid now 3");

  now = manifest();
  now.seeds = {0, 1};
  CHECK(describe_grid_change(manifest(), now, no_trials, "/nonexistent") ==
        "train.seeds is [0, 1, 2] in the sweep, [0, 1] now");

  now = manifest();
  now.metrics.push_back({"train.episodes", false});
  CHECK(describe_grid_change(manifest(), now, no_trials, "/nonexistent") ==
        "the metrics are [eval.mean_return] in the sweep, [eval.mean_return, train.episodes] now");

  // Same manifests and no trial written: the general phrase.
  CHECK_THAT(describe_grid_change(manifest(), manifest(), no_trials, "/nonexistent"),
             Catch::Contains("was edited"));
}
