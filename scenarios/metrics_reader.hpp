#pragma once
// Private to scenarios/: the `metrics:` section of a scenario (control metrics of rlx eval,
// rlx simulate and sweep metrics; core/control/control_metrics.hpp).
#include "scenarios/scenario.hpp"
#include "scenarios/yaml_reader.hpp"

namespace rlx::scenario_detail {

// The scalar options through their schema, `limits:` as name: [lo, hi] with lo <= hi.
// Formula names are checked when the env is built (scenarios/build_env.hpp).
void read_metrics(Reader& r, const Entry& section, ControlMetricsConfig& mc);

}  // namespace rlx::scenario_detail
