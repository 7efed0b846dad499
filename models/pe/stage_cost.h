// What one item costs a PE (Stage::process returns it): plain data, no
// SystemC, so that the cost formulas (sfast_cost.h, abmof_cost.h) serve
// both the SystemC PEs and the re-timer (retime/chain_retimer.h).
#pragma once
#include <array>
#include <cstdint>

namespace edflow::pe {

struct Cost {
  uint64_t ii = 1;          // cycles the PE is busy with the item
  uint64_t latency = 1;     // cycles from accepting to writing the result
  bool emit = true;         // false: the item leaves the stream here
  bool streaming = false;   // the result streams out column by column from
                            // `latency` on, until the PE is done with it
};

// The kind of an item as the PE knows it when it is done with it (an SFAST
// PE before finalCornerChecking cannot know a corner yet): what its cost
// statistics are kept by (item_service.h).
enum class ItemKind : uint8_t {
  Other,     // not a corner (or not known to be one yet), no rotation
  Corner,    // SFAST's corner, not matched (not at ABMOF yet, or its flow skipped)
  Matched,   // ABMOF's matching PEs run for it (a corner, or every event when dense)
  Rotation,  // the event rotates the slices (SFAST's copy or ABMOF's: the same events as built)
};
inline constexpr std::array<const char*, 4> kItemKindNames{"other", "corner", "matched", "rotation"};

// Branch-free: a per-item cost on every stage (mispredicted branches on
// the corner flag cost more than the arithmetic). The rule; kind_of
// (item_service.h) applies it to a token, the re-timer to its trace.
inline ItemKind kind_from(bool rotated, bool matched, bool corner) {
  const unsigned rest = matched ? 2u : unsigned{corner};
  return static_cast<ItemKind>(rotated ? 3u : rest);
}

}  // namespace edflow::pe
