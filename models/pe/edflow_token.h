// What travels between the EDFLOW PEs for one event: the event, the
// configuration sampled when it entered each IP, and each stage's result.
// The RWSlices -> ColSad hop also carries the pixels read from slice memory
// (PatchToken), so matching can run after later events were accumulated.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include "models/bus/dvs_event.h"
#include "reference/abmof_as_built.h"
#include "reference/efast.h"
#include "reference/sfast_as_built.h"
#include "reference/sfast_ranker.h"

namespace edflow::pe {

struct EdflowToken {
  DvsEvent e;
  // When the PE before finished streaming this event's columns (0: the
  // item was handed over whole). A column-streaming PE cannot finish an
  // event before its last column has arrived.
  sim::Tick stream_end = 0;
  // SFAST
  uint32_t sfast_config = 0;
  ref::SfastPreProcessed pre;
  ref::RingValues outer, inner;
  ref::RingRanks ranks;
  ref::SfastResult sfast;
  // EFAST (edflow.corner_detector = efast, in place of SFAST)
  ref::EfastStep efast;
  // ABMOF
  uint32_t abmof_config = 0;
  bool corner = false;     // SFAST's flag, ABMOF's select
  bool matched = false;    // the matching PEs run for this event
  bool skipped = false;    // flow skipped: input FIFO at least half full (§3.2.5)
  ref::SliceStep step;     // rotation decision and write slot
  double slice_interval_us = 0;
  std::array<ref::InitOffset, 3> init{};
  std::array<ref::ScaleMatch, 3> match{};
  ref::AbmofResult result;
};

struct PatchToken {
  EdflowToken t;
  // Only for matched events. On the heap: the token moves through 2-3
  // FIFOs per scale, and a pointer moves where a 2.8 KB patch would be
  // copied 3 times per hop.
  std::unique_ptr<ref::MatchPatch> patch;
};

inline sim::Tick& stream_end(EdflowToken& t) { return t.stream_end; }
inline sim::Tick& stream_end(PatchToken& t) { return t.t.stream_end; }
inline const DvsEvent& event_of(const EdflowToken& t) { return t.e; }
inline const DvsEvent& event_of(const PatchToken& t) { return t.t.e; }

}  // namespace edflow::pe
