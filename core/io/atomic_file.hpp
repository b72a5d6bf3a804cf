#pragma once
// Files appear whole or not at all: written to a temporary beside the target, flushed to
// disk, then renamed over it (POSIX rename is atomic within a file system).
#include <string>

namespace rlx {

// Throws std::runtime_error naming the path and the system error.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace rlx
