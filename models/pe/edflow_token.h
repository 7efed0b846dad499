// What travels between the EDFLOW PEs for one event: the event, the
// configuration sampled when it entered each IP, and each stage's result.
// The RWSlices -> ColSad hop also carries the pixels read from slice memory
// (PatchToken), so matching can run after later events were accumulated.
// Both travel by handle (token_pool.h): the FIFOs hold TokenRef (8 B) and
// PatchToken (16 B), each PE works on the pooled record in place.
#pragma once
#include <array>
#include <cstdint>
#include <optional>

#include "models/bus/dvs_event.h"
#include "models/pe/token_pool.h"
#include "reference/abmof_as_built.h"
#include "reference/efast.h"
#include "reference/sfast_as_built.h"
#include "reference/sfast_ranker.h"
#include "sim/timed_fifo.h"

namespace edflow::pe {

struct EdflowToken {
  bus::DvsEvent e;
  // When the PE before finished streaming this event's columns (0: the
  // item was handed over whole). A column-streaming PE cannot finish an
  // event before its last column has arrived.
  sim::Tick stream_end = 0;
  // When the DAVIS controller wrote it into the IP input FIFO (the work
  // trace's, retime/work_trace.h).
  sim::Tick ip_written = 0;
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

// The per-event records of a platform, and their handle.
using TokenPool = Pool<EdflowToken>;
using TokenRef = TokenPool::Ref;
// The matched events' pixels, pooled per IP (RWSlices takes one per scale,
// it goes back when ColSad is done with it).
using PatchPool = Pool<ref::MatchPatch>;
using PatchRef = PatchPool::Ref;

struct PatchToken {
  TokenRef t;
  PatchRef patch;  // only for matched events
};

// The streams between the PEs: an event stream carries token handles, a
// column stream the token with its patch.
using TokenFifo = sim::TimedFifo<TokenRef>;
using PatchFifo = sim::TimedFifo<PatchToken>;

inline sim::Tick& stream_end(EdflowToken& t) { return t.stream_end; }
inline sim::Tick& stream_end(PatchToken& t) { return t.t->stream_end; }
inline const bus::DvsEvent& event_of(const EdflowToken& t) { return t.e; }
inline const bus::DvsEvent& event_of(const PatchToken& t) { return t.t->e; }

}  // namespace edflow::pe
