#pragma once
// Reading a file whole, but never more than a limit: /dev/zero, a pipe or a runaway file
// named where rlx expects one of its own small files is refused after `limit` + 1 bytes
// instead of filling memory. The limits are listed in docs/reliability.md (input limits).
#include <cstddef>
#include <string>

namespace rlx {

// JSON and YAML files that rlx writes into run and sweep directories and reads back
// (summary.json, complete.json, result.json, sweep.json, config.yaml).
inline constexpr std::size_t kMaxRunFileBytes = std::size_t{16} << 20;

// The bytes of `path`. Throws std::runtime_error for a directory, an unreadable file, or one
// longer than `limit`: "'PATH' is larger than 16 MiB, the <limit_name> limit".
std::string read_file_bounded(const std::string& path, std::size_t limit,
                              const std::string& limit_name);

// "16 MiB", "100000000 bytes": a limit as the messages and docs write it.
std::string size_text(std::size_t bytes);

}  // namespace rlx
