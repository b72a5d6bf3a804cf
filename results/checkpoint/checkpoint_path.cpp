#include "results/checkpoint/checkpoint_path.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "core/io/safetensors.hpp"

namespace rlx {
namespace fs = std::filesystem;

namespace {

constexpr const char* kName = "checkpoint.safetensors";

// The checkpoints up to four levels below `dir` (a sweep's DIR/trials/<setting>/seed0), in
// path order, and how many there are; the walk stops after 10,000 entries.
std::vector<fs::path> checkpoints_below(const fs::path& dir) {
  std::vector<fs::path> found;
  std::error_code ec;
  long seen = 0;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (++seen > 10000) break;
    if (it.depth() >= 4) it.disable_recursion_pending();
    if (it->path().filename() == kName && it->is_regular_file(ec)) found.push_back(it->path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

std::string checkpoint_file(const std::string& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return path;
  const fs::path own = fs::path(path) / kName;
  if (fs::is_regular_file(own, ec)) return own.string();
  const auto below = checkpoints_below(path);
  if (below.empty())
    throw CheckpointError(fmt::format(
        "'{}' is a directory holding no {}; expected a checkpoint written by rlx train (or its "
        "trial directory, DIR/seed0)",
        path, kName));
  throw CheckpointError(fmt::format(
      "'{}' is a directory{}; did you mean {}?", path,
      below.size() > 1 ? fmt::format(" ({} checkpoints below it)", below.size()) : std::string(),
      below.front().lexically_normal().string()));
}

}  // namespace rlx
