#pragma once
// Files appear whole or not at all: written to a temporary beside the target, flushed to
// disk, then renamed over it (POSIX rename is atomic within a file system). The temporary is
// named "<target>.tmp.<pid>"; a process killed mid-write leaves it behind, and the next
// --resume removes it (remove_stale_temporaries).
//
// Test-only fault injection (never set outside the test suite; it changes no result, only
// when the process dies or a write fails), read once from the environment:
//   RLX_TEST_KILL_AFTER_RENAME=N   raise a signal right after the N-th rename (1-based)
//                                  this process makes here;
//   RLX_TEST_KILL_RENAME_MATCH=S   count only renames onto paths that contain S;
//   RLX_TEST_KILL_SIGNAL=SIG       the signal: 9 (SIGKILL, the default), 15 or 2;
//   RLX_TEST_ENOSPC_AFTER_BYTES=N  writes fail with ENOSPC ("No space left on device") once
//                                  this process has written N bytes here: a full disk.
// tests/test_resume_kill.cpp kills a run at every commit point with them.
#include <stdexcept>
#include <string>

namespace rlx {

// The command's own output could not be written (disk full, permissions, --out under /proc):
// the message names the path and the system error. The CLI reports it and exits 2.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws IoError naming the path and the system error.
void write_file_atomic(const std::string& path, const std::string& content);

// Creates `dir` and its parents; throws IoError "cannot create directory 'DIR': reason"
// (a file in the way, a read-only or virtual file system).
void create_directory(const std::string& dir);

// Removes "<name>.tmp.<pid>" files in `dir` and below that this process did not create:
// what a killed writer left. Returns how many it removed.
int remove_stale_temporaries(const std::string& dir);

// Unlinks `path` (no error when it is missing) and flushes its directory, so that the removal
// is on disk before whatever the caller writes next. Throws IoError.
void remove_file_durably(const std::string& path);

}  // namespace rlx
