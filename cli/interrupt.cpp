#include "cli/interrupt.hpp"

#include <cstdlib>

namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void rlx_on_sigint(int) {
  if (g_stop) std::_Exit(130);
  g_stop = 1;
}

}  // namespace

namespace rlx::cli {

const volatile std::sig_atomic_t* install_interrupt_handler() {
  std::signal(SIGINT, rlx_on_sigint);
  return &g_stop;
}

}  // namespace rlx::cli
