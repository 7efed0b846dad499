#include "sim/run.h"

#include <chrono>

#include <fmt/format.h>
#include <systemc>
#include <tlm>

#include "sim/interrupt.h"
#include "sim/pe.h"
#include "sim/timed_fifo.h"

namespace edflow::sim {

std::string RunOutcome::deadlock_message() const {
  std::string s = fmt::format("deadlock at {:.3f} us:", deadlock_time / 1e6);
  for (auto& b : blocked)
    s += fmt::format(" {} waits on {} ({} at {:.3f} us);", b.process, b.fifo, b.reason,
                     b.local_time / 1e6);
  return s;
}

RunOutcome run_to_completion(Tick quantum) {
  tlm::tlm_global_quantum::instance().set(to_sc_time(quantum));
  const auto t0 = std::chrono::steady_clock::now();
  sc_core::sc_start();
  RunOutcome out;
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto* f : FifoBase::all()) out.end_time = std::max(out.end_time, f->last_activity());
  out.halted = halted();
  for (auto* pe : Pe::all())
    if (!pe->finished() && !out.halted) out.deadlock = true;
  if (out.deadlock) {
    out.blocked = blocked_processes();
    for (auto& b : out.blocked) out.deadlock_time = std::max(out.deadlock_time, b.local_time);
  }
  for (auto* f : FifoBase::all()) f->finalize(out.end_time);
  return out;
}

}  // namespace edflow::sim
