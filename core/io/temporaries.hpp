#pragma once
// The temporaries "<target>.tmp.<pid>" that atomic writes (atomic_file, streamed_file) leave
// when their process is killed mid-write, and their removal. A temporary is stale when the
// process named by its pid is no longer running.
#include <string>

namespace rlx {

// Removes "<name>.tmp.<pid>" files in `dir` and below that this process did not create:
// what a killed writer left (--resume). Returns how many it removed.
int remove_stale_temporaries(const std::string& dir);

// Removes "<path>.tmp.<pid>" beside `path` whose writer is no longer running: called once
// `path` itself is written, so a rerun after a kill leaves no temporary behind.
void remove_stale_temporaries_of(const std::string& path);

// Whether `dir` holds nothing but stale temporaries (in it and in subdirectories holding
// only such): what a command killed at its first write leaves. The caller may then treat
// it as empty, after remove_stale_temporaries.
bool holds_only_stale_temporaries(const std::string& dir);

}  // namespace rlx
