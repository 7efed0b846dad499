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
#include "models/pe/stage_cost.h"
#include "sim/kind_histogram.h"
#include "sim/stats.h"

namespace edflow::pe {

// The kind of an item (stage_cost.h, kind_from) as the PE knows it from its token.
inline ItemKind kind_of(const EdflowToken& t) {
  return kind_from(t.step.rotated | t.sfast.pre.rotated, t.matched, t.corner);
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
