#include "sim/interrupt.h"

#include <chrono>
#include <cstdlib>
#include <sys/time.h>
#include <unistd.h>

#include <systemc>

namespace edflow::sim {

namespace detail {
volatile std::sig_atomic_t g_stop_asked = 0;
}

static volatile std::sig_atomic_t g_interrupts = 0;  // SIGINT or SIGTERM
static volatile std::sig_atomic_t g_watchdog = 0;    // SIGALRM of the armed watchdog
static bool g_halted = false;
static bool g_grace_started = false;
static std::chrono::steady_clock::time_point g_grace_end;

static void on_stop_signal(int) {
  g_interrupts = g_interrupts + 1;
  detail::g_stop_asked = 1;
  if (g_interrupts >= 2) {
    static const char msg[] = "\nedflow-vp: interrupted twice, exiting without a report\n";
    [[maybe_unused]] auto n = write(2, msg, sizeof msg - 1);
    std::_Exit(130);
  }
}

static void on_watchdog(int) {
  g_watchdog = 1;
  detail::g_stop_asked = 1;
}

void install_interrupt_handler() {
  struct sigaction sa = {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

void arm_watchdog(double seconds) {
  if (!(seconds > 0)) return;
  // Installed only when armed: a test harness's alarm() (tests/support/
  // isolated.cpp) must keep killing the process otherwise.
  struct sigaction sa = {};
  sa.sa_handler = on_watchdog;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGALRM, &sa, nullptr);
  const auto us = static_cast<long long>(seconds * 1e6);
  itimerval t = {};
  t.it_value.tv_sec = static_cast<time_t>(us / 1'000'000);
  t.it_value.tv_usec = static_cast<suseconds_t>(us % 1'000'000);
  setitimer(ITIMER_REAL, &t, nullptr);
}

bool interrupt_requested() { return g_interrupts > 0 || g_watchdog != 0; }

void set_interrupt_requested(bool on) {
  g_interrupts = on ? 1 : 0;
  g_watchdog = 0;
  detail::g_stop_asked = on ? 1 : 0;
  g_halted = false;
  g_grace_started = false;
}

StopReason stop_reason() {
  if (g_interrupts > 0) return StopReason::Signal;
  if (g_watchdog) return StopReason::Watchdog;
  return StopReason::None;
}

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::Signal: return "signal";
    case StopReason::Watchdog: return "watchdog";
    case StopReason::None: break;
  }
  return "none";
}

void halt_if_overdue() {
  if (g_halted) return;
  const auto now = std::chrono::steady_clock::now();
  if (!g_grace_started) {
    g_grace_started = true;
    g_grace_end = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(kDrainGraceS));
    return;
  }
  if (now < g_grace_end) return;
  g_halted = true;
  // Said once, here, in the tool's words (the kernel's own info line would
  // go to stdout).
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  static const char msg[] = "edflow-vp: the pipeline did not drain after the stop request: stopped where it was\n";
  [[maybe_unused]] auto n = write(2, msg, sizeof msg - 1);
  sc_core::sc_stop();
}

bool halted() { return g_halted; }

}  // namespace edflow::sim
