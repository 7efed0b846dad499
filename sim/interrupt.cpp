#include "sim/interrupt.h"

#include <csignal>
#include <cstdlib>
#include <unistd.h>

namespace edflow::sim {

static volatile std::sig_atomic_t g_interrupts = 0;

static void on_sigint(int) {
  g_interrupts = g_interrupts + 1;
  if (g_interrupts >= 2) {
    static const char msg[] = "\nedflow-vp: interrupted twice, exiting without a report\n";
    [[maybe_unused]] auto n = write(2, msg, sizeof msg - 1);
    std::_Exit(130);
  }
}

void install_interrupt_handler() {
  struct sigaction sa = {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupt_requested() { return g_interrupts > 0; }
void set_interrupt_requested(bool on) { g_interrupts = on ? 1 : 0; }

}  // namespace edflow::sim
