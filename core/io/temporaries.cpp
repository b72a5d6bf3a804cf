#include "core/io/temporaries.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace rlx {
namespace {

namespace fs = std::filesystem;

// "<name>.tmp.<digits>"; the pid in `pid`.
bool is_temporary_name(const std::string& name, long& pid) {
  const auto at = name.rfind(".tmp.");
  if (at == std::string::npos || at == 0 || at + 5 == name.size()) return false;
  for (std::size_t i = at + 5; i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return false;
  if (name.size() - at - 5 > 9) return false;  // no pid is that long
  pid = std::atol(name.c_str() + at + 5);
  return true;
}

// Whether the process `pid` is gone (kill(pid, 0) says no such process); this one is not.
bool writer_gone(long pid) {
  if (pid <= 0 || pid == static_cast<long>(::getpid())) return false;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

int remove_stale_temporaries(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  const long own = static_cast<long>(::getpid());
  std::vector<fs::path> stale;  // collected first: removing while iterating is unspecified
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    long pid = 0;
    if (it->is_regular_file(ec) && is_temporary_name(it->path().filename().string(), pid) &&
        pid != own)
      stale.push_back(it->path());
  }
  int removed = 0;
  for (const auto& p : stale) removed += fs::remove(p, ec) ? 1 : 0;
  return removed;
}

void remove_stale_temporaries_of(const std::string& path) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = target.filename().string() + ".tmp.";
  std::error_code ec;
  std::vector<fs::path> stale;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::end(it); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    if (writer_gone(std::atol(digits.c_str()))) stale.push_back(it->path());
  }
  for (const auto& p : stale) fs::remove(p, ec);
}

bool holds_only_stale_temporaries(const std::string& dir) {
  std::error_code ec;
  bool any = false;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_directory(ec)) continue;
    long pid = 0;
    if (!it->is_regular_file(ec) || !is_temporary_name(it->path().filename().string(), pid) ||
        !writer_gone(pid))
      return false;
    any = true;
  }
  return any && !ec;
}

}  // namespace rlx
