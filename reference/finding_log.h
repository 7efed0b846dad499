// Collects the as-built quirks the reference sees, without allocating per
// event: each quirk has a fixed slot holding its first occurrence (event
// index, t_us) and a count. findings() turns them into common/finding.h
// Findings for reports; an optional sink hears each quirk once, when it
// first happens.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "common/finding.h"
#include "common/finding_registry.h"

namespace edflow::ref {

// Every misbehaviour of the HLS C models the reference reproduces or detects.
enum class Quirk : uint8_t {
  SfastRingReadOutOfRange,     // sfast.cpp rwSAE: ring read outside the slice copy (10-bit wrap)
  SfastWriteOutOfRange,        // event address outside the 512x512 slice memory
  SfastEventsOutDoubled,       // combineOutputStream counts each event twice
  AbmofSliceReadOutOfRange,    // readBlockCols*: pixel outside the slice arrays
  AbmofWriteOutOfRange,        // writePixScale*: event outside the slice arrays
  AbmofAreaOutOfRange,         // area counter index outside the 32x32 registers
  AbmofReorderReadOutOfRange,  // reOrderStreamScale0: NPC padding reads past tagBlockCol[30]
  AbmofValidCount9BitWrap,     // accumulateStreamScale*: 9-bit valid-pixel sum wrapped
  AbmofZeroCountInInnerLoop,   // scale 0/1 reference zero count added 7 times
  AbmofZeroCountChangedResult, // ... and that changed the block's validity
  AbmofDeltaTs9BitWrap,        // status 0x18: (t - t_last) >> 9 exceeds 9 bits
  AbmofFeedbackSum16BitWrap,   // vector count / radius sum wrapped at 16 bits
  AbmofResultBitsUnassigned,   // result word bits 16..11 are never assigned
  AbmofInvalidScaleSeedsNext,  // a scale without minimum (0x3f) still seeds the next (+8 px)
  AbmofRotationBeforeClear,    // background clear (thesis variant): the spare slice was not clean yet
  AbmofRotationStalledForClear,  // ... and the rotation waited for the clear (stall_early_rotation)
  kCount
};

// The quirk's entry in the findings registry (code, place, message).
const FindingInfo& quirk_info(Quirk q);

class FindingLog {
 public:
  FindingLog() = default;
  explicit FindingLog(FindingSink sink) : sink_(std::move(sink)) {}

  // The event being processed: what report() attributes a quirk to.
  void set_event(int64_t index, int64_t t_us) {
    event_index_ = index;
    t_us_ = t_us;
  }
  void report(Quirk q) { report(q, 1); }
  // n occurrences at once, as n report(q) calls (none for n = 0).
  void report(Quirk q, uint64_t n) {
    Slot& s = slots_[static_cast<size_t>(q)];
    const bool first = s.count == 0 && n > 0;
    s.count += n;
    if (first) {
      s.event_index = event_index_;
      s.t_us = t_us_;
      if (sink_) sink_(make(q, s));
    }
  }
  uint64_t count(Quirk q) const { return slots_[static_cast<size_t>(q)].count; }
  int64_t first_event(Quirk q) const { return slots_[static_cast<size_t>(q)].event_index; }
  // One Finding per quirk seen, in enum order, with its total occurrences.
  std::vector<Finding> findings() const;

 private:
  struct Slot {
    uint64_t count = 0;
    int64_t event_index = -1;
    int64_t t_us = -1;
  };
  Finding make(Quirk q, const Slot& s) const;
  std::array<Slot, static_cast<size_t>(Quirk::kCount)> slots_{};
  FindingSink sink_;
  int64_t event_index_ = -1;
  int64_t t_us_ = -1;
};

// Reports q to log when log is set (blocks may run without a log).
inline void note(FindingLog* log, Quirk q) {
  if (log) log->report(q);
}

}  // namespace edflow::ref
