#include "core/io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

namespace rlx {
namespace {

namespace fs = std::filesystem;

// The RLX_TEST_ fault-injection settings (see the header); all off unless a test sets them.
struct FaultInjection {
  long kill_after_rename = 0;  // 0 = never
  std::string rename_match;
  int signal = SIGKILL;
  long long enospc_after_bytes = -1;  // < 0 = never
  std::atomic<long> renames{0};
  std::atomic<long long> bytes{0};

  FaultInjection() {
    if (const char* v = std::getenv("RLX_TEST_KILL_AFTER_RENAME")) kill_after_rename = std::atol(v);
    if (const char* v = std::getenv("RLX_TEST_KILL_RENAME_MATCH")) rename_match = v;
    if (const char* v = std::getenv("RLX_TEST_KILL_SIGNAL")) signal = std::atoi(v);
    if (const char* v = std::getenv("RLX_TEST_ENOSPC_AFTER_BYTES"))
      enospc_after_bytes = std::atoll(v);
  }
  // Whether this write of `n` bytes is to fail as on a full disk.
  bool disk_full(std::size_t n) {
    if (enospc_after_bytes < 0) return false;
    return bytes.fetch_add(static_cast<long long>(n)) + static_cast<long long>(n) >
           enospc_after_bytes;
  }
  void renamed(const std::string& path) {
    if (kill_after_rename <= 0) return;
    if (!rename_match.empty() && path.find(rename_match) == std::string::npos) return;
    if (renames.fetch_add(1) + 1 == kill_after_rename) ::raise(signal);
  }
};

FaultInjection& faults() {
  static FaultInjection f;
  return f;
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: the rename itself is what makes a file appear whole
  ::fsync(fd);
  ::close(fd);
}

// "<name>.tmp.<digits>"; the pid in `pid`.
bool is_temporary_name(const std::string& name, long& pid) {
  const auto at = name.rfind(".tmp.");
  if (at == std::string::npos || at == 0 || at + 5 == name.size()) return false;
  for (std::size_t i = at + 5; i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return false;
  pid = std::atol(name.c_str() + at + 5);
  return true;
}

}  // namespace

void create_directory(const std::string& dir) {
  std::error_code ec;
  // The nearest existing ancestor must be a directory ("--out results.csv/x" names a file).
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec))
        throw IoError("cannot create directory '" + dir + "': '" + p.string() +
                      "' is a file; expected a directory");
      break;
    }
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir, ec);
  if (ec) throw IoError("cannot create directory '" + dir + "': " + ec.message());
  if (!fs::is_directory(dir, ec))
    throw IoError("cannot create directory '" + dir + "': a file of that name is in the way");
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const fs::path target(path);
  if (target.has_parent_path()) create_directory(target.parent_path().string());
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  auto fail = [&](const std::string& what) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw IoError("cannot write '" + path + "': " + what + ": " + err);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("open");
  std::size_t done = 0;
  while (done < content.size()) {
    const std::size_t want = content.size() - done;
    ssize_t n = -1;
    if (faults().disk_full(want))
      errno = ENOSPC;
    else
      n = ::write(fd, content.data() + done, want);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      errno = e;
      fail("write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    errno = e;
    fail("fsync");
  }
  if (::close(fd) != 0) fail("close");
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename");
  faults().renamed(path);
}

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

void remove_file_durably(const std::string& path) {
  if (::unlink(path.c_str()) != 0) {
    if (errno == ENOENT) return;
    throw IoError("cannot remove '" + path + "': " + std::strerror(errno));
  }
  sync_directory(fs::path(path).parent_path());
}

}  // namespace rlx
