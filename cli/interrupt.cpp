#include "cli/interrupt.hpp"

#include <cstdlib>

namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void rlx_on_stop_signal(int signal) {
  if (g_stop) std::_Exit(128 + g_stop);
  g_stop = signal;
}

}  // namespace

namespace rlx::cli {

const volatile std::sig_atomic_t* install_interrupt_handler() {
  std::signal(SIGINT, rlx_on_stop_signal);
  std::signal(SIGTERM, rlx_on_stop_signal);
  return &g_stop;
}

int interrupted_exit_code(std::sig_atomic_t signal) { return 128 + (signal ? signal : SIGINT); }

}  // namespace rlx::cli
