#pragma once
// The command line that continues an interrupted `rlx train` or `rlx sweep`: the same
// scenario, --out and --set options as the run (each quoted for a POSIX shell), plus
// --resume, so that pasting the hint continues the run instead of being refused as "a
// different scenario (or other --set values)".
#include <string>
#include <vector>

namespace rlx {

// `text` as one word of a POSIX shell: unchanged when it holds only [A-Za-z0-9_./=:,+-@%],
// else in single quotes with each ' written '\''.
std::string shell_quote(const std::string& text);

// "rlx <command> <file> --out <out> [<extra>...] [--set <o>]... --resume", every word quoted.
std::string resume_command(const std::string& command, const std::string& file,
                           const std::string& out, const std::vector<std::string>& overrides,
                           const std::vector<std::string>& extra = {});

}  // namespace rlx
