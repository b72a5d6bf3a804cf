#pragma once
// Ctrl-C for long commands (train, sweep): the first SIGINT sets a flag that the running
// trials poll between chunks (they checkpoint and stop); a second one exits at once (130).
#include <csignal>

namespace rlx::cli {

// Installs the handler and returns the flag it sets.
const volatile std::sig_atomic_t* install_interrupt_handler();

}  // namespace rlx::cli
