#pragma once
// Running the rlx binary from tests: a command's exit code and output, a file's text, a
// background process to interrupt (SIGINT) or kill (SIGKILL) mid-run, and a private
// temporary directory.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace rlx::test {

// AddressSanitizer reserves terabytes of shadow address space at start-up, so the 1 GiB
// `ulimit -v` of the bad-input tests cannot apply under it (RLX_SANITIZE); ASan then guards
// memory itself. ulimit_prefix() is "ulimit -v KiB; " or, under ASan, nothing.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif
inline std::string ulimit_prefix(long kib) {
  return kAddressSanitizer ? std::string() : "ulimit -v " + std::to_string(kib) + "; ";
}

// Runs the shell command `cmd`; returns pclose's raw wait status, its stdout in `output`.
int run_shell(const std::string& cmd, std::string& output);
// Runs `rlx ARGS` through the shell; returns the exit code, stdout+stderr in `output`.
int run_rlx(const std::string& args, std::string& output);

std::string read_file(const std::string& path);
// Writes `text` to `path` byte for byte (a hand-made bad input).
void write_text(const std::string& path, const std::string& text);

// Starts `rlx ARGS...` (stderr to /dev/null) without a shell; returns its pid.
pid_t spawn_rlx(const std::vector<std::string>& args);
// Sends `signal` to `pid` and waits for it; returns the raw wait status.
int signal_and_wait(pid_t pid, int signal);

// A new empty directory <system temp>/rlx_<stem>_XXXXXX (mkdtemp), so tests that ctest runs
// in parallel, or two checkouts testing at once, never share one; removed with everything in
// it when the TempDir goes out of scope.
class TempDir {
 public:
  explicit TempDir(const std::string& stem);
  // Under `parent` instead (e.g. memory_temp_root(), for tests that write many small files:
  // on a tmpfs their fsyncs cost nothing).
  TempDir(const std::string& stem, const std::filesystem::path& parent);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& str() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const {
    return std::filesystem::path(path_) / name;
  }
  operator std::filesystem::path() const { return path_; }

 private:
  std::string path_;
};

// /dev/shm when it is a writable directory (a tmpfs on Linux), else the system temp directory.
std::filesystem::path memory_temp_root();

}  // namespace rlx::test
