// What a PE itself needs per item: the cycles of its cost formula (Cost::ii),
// without waiting for input, for output room or for a streaming
// predecessor's last column. That is the interval it would sustain as the
// pipeline's bottleneck; the achieved interval (Pe::ii) is mostly the input's
// spacing. Kept per kind of item, because the EDFLOW PEs' costs are data
// dependent (a matched event costs ColSad 68-100 cycles, any other 1), and
// beside it, for column-streaming PEs, the latency to the last column.
//
// The report (sim/report_service.cpp) finds these statistics by name:
// "service_cycles" and "latency_stream_end".
#pragma once
#include <array>
#include <cstdint>

#include "models/pe/edflow_token.h"
#include "sim/kind_histogram.h"
#include "sim/stats.h"

namespace edflow::pe {

// The kind of an item as the PE knows it when it is done with it (an SFAST
// PE before finalCornerChecking cannot know a corner yet).
enum class ItemKind : uint8_t {
  Other,     // not a corner (or not known to be one yet), no rotation
  Corner,    // SFAST's corner, not matched (not at ABMOF yet, or its flow skipped)
  Matched,   // ABMOF's matching PEs run for it (a corner, or every event when dense)
  Rotation,  // the event rotates the slices (SFAST's copy or ABMOF's: the same events as built)
};
inline constexpr std::array<const char*, 4> kItemKindNames{"other", "corner", "matched", "rotation"};

// Branch-free: a per-item cost on every stage (mispredicted branches on
// the corner flag cost more than the arithmetic).
inline ItemKind kind_of(const EdflowToken& t) {
  const unsigned rotated = unsigned{t.step.rotated} | unsigned{t.sfast.pre.rotated};
  const unsigned rest = t.matched ? 2u : unsigned{t.corner};
  return static_cast<ItemKind>(rotated ? 3u : rest);
}
inline ItemKind kind_of(const PatchToken& p) { return kind_of(*p.t); }

class ItemService {
 public:
  ItemService(sim::StatGroup& g, double period)
      : by_kind_(g.make<sim::KindHistogram>(
            "service_cycles", "cycles",
            "cycles of the PE's own work per item (its cost formula), by kind of item",
            std::vector<std::string>(kItemKindNames.begin(), kItemKindNames.end()))),
        dense_(by_kind_.dense()),
        stream_end_(g.distribution("latency_stream_end", "cycles",
                                   "accept to the last column written (column-streaming results)",
                                   period)) {}

  void sample(ItemKind k, uint64_t cycles) {
    const size_t kind = static_cast<size_t>(k);
    if (cycles < sim::KindHistogram::kDense) [[likely]] ++dense_[kind * sim::KindHistogram::kDense + cycles];
    else by_kind_.add_slow(kind, cycles);
  }
  void sample_stream_end(sim::Tick latency) { stream_end_.sample(latency); }

 private:
  sim::KindHistogram& by_kind_;
  uint64_t* const dense_;  // by_kind_'s counts: one load per item instead of two
  sim::Distribution& stream_end_;
};

}  // namespace edflow::pe
