#pragma once
// Files appear whole or not at all: written to a temporary beside the target, flushed to
// disk, then renamed over it (POSIX rename is atomic within a file system). The temporary is
// named "<target>.tmp.<pid>"; a process killed mid-write leaves it behind, and the next
// write of the same file, or --resume, removes it (core/io/temporaries.hpp). Tests kill a
// run at any stage of any write through core/io/fault_injection.hpp.
#include <stdexcept>
#include <string>

#include "core/io/temporaries.hpp"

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

// Unlinks `path` (no error when it is missing) and flushes its directory, so that the removal
// is on disk before whatever the caller writes next. Throws IoError.
void remove_file_durably(const std::string& path);

}  // namespace rlx
