#pragma once
// A checkpoint as the user names it to `rlx eval`, `rlx simulate --policy` or `rlx export`:
// the file, or a trial directory (DIR/seed0), which stands for its checkpoint.safetensors.
#include <string>

namespace rlx {

// `path` itself unless it is a directory; a trial directory's checkpoint.safetensors; for
// another directory (a train run, a sweep) throws CheckpointError "'DIR' is a directory;
// did you mean DIR/seed0/checkpoint.safetensors?" naming the first checkpoint below it.
std::string checkpoint_file(const std::string& path);

}  // namespace rlx
