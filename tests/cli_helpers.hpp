#pragma once
// Running the rlx binary from tests: a command's exit code and output, a file's text, and
// a background process to interrupt (SIGINT) or kill (SIGKILL) mid-run.
#include <sys/types.h>

#include <string>
#include <vector>

namespace rlx::test {

// Runs `rlx ARGS` through the shell; returns the exit code, stdout+stderr in `output`.
int run_rlx(const std::string& args, std::string& output);

std::string read_file(const std::string& path);

// Starts `rlx ARGS...` (stderr to /dev/null) without a shell; returns its pid.
pid_t spawn_rlx(const std::vector<std::string>& args);
// Sends `signal` to `pid` and waits for it; returns the raw wait status.
int signal_and_wait(pid_t pid, int signal);

}  // namespace rlx::test
