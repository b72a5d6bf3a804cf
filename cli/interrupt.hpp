#pragma once
// Ctrl-C and SIGTERM for long commands (train, sweep): the first SIGINT or SIGTERM sets a
// flag that the running trials poll between chunks (they checkpoint and stop); a second one
// exits at once. SIGTERM is what Slurm sends at a job's time limit (and with
// `--signal=B:TERM@120` two minutes before it), so a cluster job ends like a Ctrl-C:
// checkpointed, continued by `--resume`.
#include <csignal>

namespace rlx::cli {

// Installs the handler for SIGINT and SIGTERM and returns the flag it sets (the number of
// the first signal, 0 before one).
const volatile std::sig_atomic_t* install_interrupt_handler();

// The exit code of a command stopped by `signal`: 128 + signal (130 for SIGINT, 143 for
// SIGTERM), as a shell reports a process killed by it.
int interrupted_exit_code(std::sig_atomic_t signal);

}  // namespace rlx::cli
