#include "core/io/fault_injection.hpp"

#include <signal.h>

#include <atomic>
#include <cstdlib>

namespace rlx::fault {
namespace {

// The RLX_TEST_ settings (see the header); all off unless a test sets them.
struct Settings {
  long kill_after[3] = {0, 0, 0};  // per Stage; 0 = never
  std::string match;
  int signal = SIGKILL;
  long long enospc_after_bytes = -1;  // < 0 = never
  std::atomic<long> count[3] = {0, 0, 0};
  std::atomic<long long> bytes{0};

  Settings() {
    const char* names[3] = {"RLX_TEST_KILL_AFTER_WRITE", "RLX_TEST_KILL_AFTER_FSYNC",
                            "RLX_TEST_KILL_AFTER_RENAME"};
    for (int i = 0; i < 3; ++i)
      if (const char* v = std::getenv(names[i])) kill_after[i] = std::atol(v);
    if (const char* v = std::getenv("RLX_TEST_KILL_RENAME_MATCH")) match = v;
    if (const char* v = std::getenv("RLX_TEST_KILL_SIGNAL")) signal = std::atoi(v);
    if (const char* v = std::getenv("RLX_TEST_ENOSPC_AFTER_BYTES"))
      enospc_after_bytes = std::atoll(v);
  }
};

Settings& settings() {
  static Settings s;
  return s;
}

}  // namespace

bool disk_full(std::size_t n) {
  Settings& s = settings();
  if (s.enospc_after_bytes < 0) return false;
  return s.bytes.fetch_add(static_cast<long long>(n)) + static_cast<long long>(n) >
         s.enospc_after_bytes;
}

void reached(Stage stage, const std::string& path) {
  Settings& s = settings();
  const int i = static_cast<int>(stage);
  if (s.kill_after[i] <= 0) return;
  if (!s.match.empty() && path.find(s.match) == std::string::npos) return;
  if (s.count[i].fetch_add(1) + 1 == s.kill_after[i]) ::raise(s.signal);
}

}  // namespace rlx::fault
