// Stopping a run early, with a report of what was simulated.
//
// Ctrl-C (SIGINT) and SIGTERM alike: the first asks the sources to stop
// feeding, so the pipeline drains and the report is still written (marked
// interrupted); a second one ends the process at once, with no report. The
// wall-clock watchdog (`run --max-wall-s S`) asks the same when it fires.
// A pipeline that does not drain within kDrainGraceS of wall time (a
// process waiting on a time that never comes) is stopped where it is: the
// kernel is stopped at the next yield of any process (every wait goes
// through DeferredWakes::yielding(), which asks halt_pending()), and the
// report says so.
#pragma once
#include <csignal>
#include <string>

namespace edflow::sim {

enum class StopReason { None, Signal, Watchdog };

void install_interrupt_handler();
// Arms the watchdog: `seconds` of wall time from now (0: none).
void arm_watchdog(double seconds);
// The sources stop feeding: a signal arrived or the watchdog fired.
bool interrupt_requested();
// For tests: behave as if Ctrl-C had been pressed (or reset, with the
// watchdog and the halt).
void set_interrupt_requested(bool on);
StopReason stop_reason();
const char* to_string(StopReason r);

// Wall time the pipeline gets to drain after a stop was asked.
inline constexpr double kDrainGraceS = 2.0;

namespace detail {
extern volatile std::sig_atomic_t g_stop_asked;
}
// A stop was asked: the yields check whether its grace has run out. One
// load per yield while none was (the flag is set by the signal handlers).
inline bool halt_pending() { return detail::g_stop_asked != 0; }
// At a yield with halt_pending(): stops the kernel (sc_stop) once the
// drain's grace has run out.
void halt_if_overdue();
// The kernel was stopped by halt_if_overdue: processes were left mid-item.
bool halted();

}  // namespace edflow::sim
