#pragma once
// Private to scenarios/: the keys of the `train:` and `env:` sections, read by their readers
// and listed by key_index (which CLI option a user may have meant as a scenario key).
#include <string>
#include <vector>

namespace rlx::scenario_detail {

inline const std::vector<std::string> kTrainKeys = {"steps",     "episodes",  "seeds",
                                                    "n_envs",    "eval",      "checkpoint_every",
                                                    "stop_when", "keep_best", "updates_every"};

inline const std::vector<std::string> kEnvKeys = {"max_steps",  "init",    "goals",
                                                  "define",     "observe", "terminate_if",
                                                  "success_if", "error",   "normalize_actions",
                                                  "actions",    "sensors", "disturbances"};

}  // namespace rlx::scenario_detail
