// Fuzz target: grid YAML text -> validated grid, what `rlx validate GRID` does (load every
// setting's scenario, build each setting's env and learner). The grid stands at
// scenarios/ci/fuzz_grid.yaml; its base: is looked up among the shipped scenarios, read
// once at start-up (a path that does not resolve is looked up by folder/file, then by file
// name, so the seeds of other folders keep their bases). Expected errors: ScenarioError and
// ConfigError.
#include <filesystem>

#include "core/config_error.hpp"
#include "fuzz/fuzz_support.hpp"
#include "results/sweep/sweep_run.hpp"
#include "scenarios/grid.hpp"

namespace {

std::optional<std::string> shipped_base(const std::string& path) {
  const auto& texts = rlx::fuzz::shipped_scenarios();
  if (const auto it = texts.find(path); it != texts.end()) return it->second;
  const std::filesystem::path p(path);
  const std::string folder_file = (p.parent_path().filename() / p.filename()).string();
  for (const auto& [name, text] : texts)
    if (name == "scenarios/" + folder_file) return text;
  for (const auto& [name, text] : texts)
    if (std::filesystem::path(name).filename() == p.filename()) return text;
  return std::nullopt;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  rlx::fuzz::silence();
  rlx::fuzz::shipped_scenarios();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const rlx::Grid g = rlx::load_grid_text(rlx::fuzz::as_text(data, size),
                                            "scenarios/ci/fuzz_grid.yaml", shipped_base);
    rlx::check_grid_builds(g);
  } catch (const rlx::ScenarioError&) {
  } catch (const rlx::ConfigError&) {
  }
  return 0;
}
