#include <spdlog/spdlog.h>

#include <algorithm>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/run_guarded.hpp"
#include "results/sweep/sweep_run.hpp"
#include "results/train/train_run.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/grid.hpp"
#include "scenarios/scenario.hpp"

namespace rlx::cli {

int run_validate(const std::vector<std::string>& files, const std::vector<std::string>& overrides) {
  int code = 0;
  for (const auto& f : files) {
    const int file_code = run_guarded(
        "validate",
        [&] {
          if (is_grid_file(f)) {
            const Grid g = load_grid(f, overrides);
            check_grid_builds(g);
            std::cout << f << ": ok (grid over " << g.base_file << ", " << g.settings.size()
                      << " settings x " << g.seeds.size() << " seeds = " << g.trial_count()
                      << " trials, " << g.metrics.size() << " metrics)\n";
            return 0;
          }
          const Scenario s = load_scenario(f, overrides);
          // Building the env compiles every formula, so a typo in an observation is caught too.
          auto env = make_env(s);
          make_metric_recorder(s, *env);  // the metrics: formulas and limit names
          // Building the learner checks the hyperparameters each learner reads itself.
          if (!s.learner.type.empty()) {
            Rng rng(0);
            make_learner(s, *env, s.train.n_envs, rng);
          }
          std::cout << f << ": ok (plant " << s.plant.type << ", " << env->obs_dim()
                    << " observations, " << env->act_dim() << " inputs"
                    << (s.learner.type.empty() ? "" : ", learner " + s.learner.type) << ")\n";
          return 0;
        },
        2);
    code = std::max(code, file_code);
  }
  return code;
}

}  // namespace rlx::cli
