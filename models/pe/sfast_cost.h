// The cycle costs of SFAST's PEs (§6.4.2) as functions of what the PE
// knows of the event: the one source of each formula, called by the
// SystemC PE's process() and by the re-timer (retime/chain_retimer.h).
#pragma once
#include <cstdint>

#include "models/pe/edflow_timing.h"
#include "models/pe/stage_cost.h"

namespace edflow::pe::cost {

// preProcessStream: the 32-step area reset loop on a rotation.
inline Cost sfast_pre_process(const SfastTiming& t, bool rotated) {
  const auto c = static_cast<uint64_t>(rotated ? t.pre_rotation_ii.get() : t.pre_ii.get());
  return {c, c};
}
inline Cost sfast_rw_sae(const SfastTiming& t) {
  const auto c = static_cast<uint64_t>(t.rw_ii.get());
  return {c, c};
}
// StreakRanker and StreakDetector: NPC ring pixels (start positions) per
// cycle; a border event (ring size 0, nothing to check) passes in one.
inline uint64_t ring_cycles(uint8_t ring_size, int npc) {
  return ring_size ? static_cast<uint64_t>((ring_size + npc - 1) / npc) : 1;
}
inline Cost streak_ranker(const SfastTiming& t, uint8_t ring_size) {
  const uint64_t c = ring_cycles(ring_size, t.npc);
  return {c, c};
}
inline Cost streak_detector(const SfastTiming& t, uint8_t ring_size) { return streak_ranker(t, ring_size); }
inline Cost final_corner_checking(const SfastTiming& t) {
  const auto c = static_cast<uint64_t>(t.condition2_cycles.get());
  return {c, c};
}
// combineOutputStream: a non-corner in filter mode leaves the stream.
inline Cost sfast_output_combine(const SfastTiming& t, bool forwarded) {
  const auto c = static_cast<uint64_t>(t.combine_cycles.get());
  return {c, c, forwarded};
}

}  // namespace edflow::pe::cost
