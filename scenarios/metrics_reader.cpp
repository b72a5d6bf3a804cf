#include "scenarios/metrics_reader.hpp"

#include <fmt/format.h>

#include "core/config_error.hpp"

namespace rlx::scenario_detail {

void read_metrics(Reader& r, const Entry& section, ControlMetricsConfig& mc) {
  const Schema<ControlMetricsConfig>& schema = control_metrics_schema();
  std::vector<std::string> keys{"limits"};
  for (const OptionInfo& o : schema.describe()) keys.push_back(o.name);
  OptionValues written;
  const auto es = r.entries(section.value, section.path, keys);
  for (const auto& e : es)
    if (e.key != "limits") written.emplace_back(e.key, r.text(e.value, e.path));
  try {
    mc = schema.read(written, "metrics");
  } catch (const ConfigError& err) {
    for (const auto& e : es)
      if ("metrics." + e.key == err.key()) r.fail(e.value, e.path, err.what());
    r.fail(section.value, section.path, err.what());
  }
  if (const Entry* limits = find_entry(es, "limits"))
    for (const auto& le : r.named_entries(limits->value, limits->path)) {
      const auto range = r.numbers(le.value, le.path);
      if (range.size() != 2 || range[0] > range[1])
        r.fail(le.value, le.path, "not a range", "[lo, hi] with lo <= hi, e.g. [-2.4, 2.4]");
      mc.limits.emplace_back(le.key, std::make_pair(range[0], range[1]));
    }
}

}  // namespace rlx::scenario_detail
