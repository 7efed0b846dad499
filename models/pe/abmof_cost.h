// The cycle costs of ABMOF's PEs (§6.4.3, §6.4.4) as functions of what the
// PE knows of the event: the one source of each formula, called by the
// SystemC PE's process() and by the re-timer (retime/chain_retimer.h).
#pragma once
#include <algorithm>
#include <cstdint>

#include "models/pe/edflow_timing.h"
#include "models/pe/stage_cost.h"

namespace edflow::pe::cost {

// (2r+1) ceil(b / NPC): ColSad / RowSummer / reOrderStream iterations.
inline uint64_t sad_iterations(int radius, int block, int npc) {
  return static_cast<uint64_t>((2 * radius + 1) * ((block + npc - 1) / npc));
}

inline Cost dvs_interface() { return {1, 1}; }
inline Cost slice_rotator(const AbmofTiming& t, bool rotated) {
  const auto c = static_cast<uint64_t>(rotated ? t.rotator_rotation_ii.get() : t.rotator_ii.get());
  return {c, c};
}

// Ports of a slice RAM bank each access kind can use: both at true dual
// port; one at single port, and at simple dual (a read port, a write port).
inline uint64_t slice_ports_per_kind(memory::PortMode m) { return m == memory::PortMode::TrueDual ? 2 : 1; }

// RWSlices' slice-RAM schedule in closed form (RwSlices::closed_form has
// the argument): `steps` pipeline steps of d cycles each, d = ceil(2 / P)
// when matched (two words per column), ceil(clears / P) otherwise (at
// least 1), for P ports per access kind. In cycles after the event's
// first: its last access and the cycle step 0 got all its ports.
struct SliceSchedule {
  uint64_t end = 0;
  uint64_t first = 0;
};
inline SliceSchedule rw_slices_schedule(uint64_t steps, uint64_t clears, bool matched, uint64_t ports) {
  const uint64_t d = matched ? (2 + ports - 1) / ports : std::max<uint64_t>(1, (clears + ports - 1) / ports);
  return {std::max<uint64_t>(1, steps * d - 1), d - 1};
}
// Its cost from the schedule (cycles after the event's first cycle).
inline Cost rw_slices(const AbmofTiming& t, int scale, bool matched, const SliceSchedule& s) {
  if (!matched) {
    const uint64_t c = s.end + 1 + static_cast<uint64_t>(t.rw_idle_overhead.get());
    return {c, c};
  }
  const uint64_t c = s.end + 1 + static_cast<uint64_t>(t.rw_overhead[scale]);
  return {c, s.first + static_cast<uint64_t>(t.stream_lead.get()), true, true};
}
// The column-streaming PEs: iterations plus a fitted overhead, the first
// column stream_lead cycles after the accept; an event without matching
// passes in one cycle.
inline Cost streaming(const AbmofTiming& t, bool matched, uint64_t iterations, int overhead) {
  if (!matched) return {1, 1};
  return {iterations + static_cast<uint64_t>(overhead), static_cast<uint64_t>(t.stream_lead.get()), true, true};
}
inline Cost reorder_stream(const AbmofTiming& t, int scale, bool matched, uint64_t iterations) {
  return streaming(t, matched, iterations, t.reorder_overhead[scale]);
}
inline Cost col_sad(const AbmofTiming& t, int scale, bool matched, uint64_t iterations) {
  return streaming(t, matched, iterations, t.colsad_overhead[scale]);
}
inline Cost row_summer(const AbmofTiming& t, int scale, bool matched, uint64_t iterations) {
  return streaming(t, matched, iterations, t.rowsum_overhead[scale]);
}
inline Cost find_stream_min(const AbmofTiming& t, bool matched) {
  if (!matched) return {1, 1};
  const auto c = static_cast<uint64_t>(2 * t.radius + 1 + t.findmin_overhead);
  return {c, c};
}
inline Cost get_init_offset() { return {1, 1}; }
inline Cost density_check_and_feedback(const AbmofTiming& t, bool rotated) {
  const auto c = static_cast<uint64_t>(rotated ? t.feedback_rotation_ii.get() : t.feedback_ii.get());
  return {c, c};
}

}  // namespace edflow::pe::cost
