// The re-timer of the EDFLOW IP's chain (issue 22): replays a work trace
// (work_trace.h) from the IP's input FIFO through SFAST's and ABMOF's PEs
// and inner FIFOs into the back end (back_end.h), for other values of the
// IP's timing parameters (kChainCovered) and the back end's
// (kBackEndCovered), without SystemC and without re-running the function.
//
// Each PE is a max-plus recurrence over its items: Stage::step
// (models/pe/stage.h) with the PE rules of sim/pe_rules.h, its cost from
// the PE's own formula (models/pe/sfast_cost.h, abmof_cost.h) applied to
// what the trace recorded of the event, the column-streaming end times
// handed on as Stage does; each FIFO the rules of sim/fifo_timing.h.
// Events go through the whole chain one after another: every time a
// stage's FIFO rule needs (the read of item n - D) is an earlier event's.
// With ABMOF's half-full skip SFAST runs up to ABMOF's input depth ahead
// (chain_retimer.cpp, Chain::advance): the decision reads the later
// events written by the accept.
//
// Where timing would change the function, the re-timer stops at the first
// such event and says so (the caller then needs a full run):
// - DVSInterface's half-full skip (abmof.skip_when_half_full) is
//   evaluated at the new timing: a skip the recorded run did not have, or
//   one it had and would not, is a change;
// - RWSlices is timed by its closed-form schedule (rw_slices.cpp): an
//   event whose clears exceed it is flagged.
// The IP input's write times come from the front-end re-timer
// (front_end_retimer.h), which flags a drop or loss that would change.
// Not covered (a recording refuses them, work_recording.cpp): the
// background slice clear, EFAST, SFAST's fake-corner and filter modes;
// nor the PL clock.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/pe/edflow_timing.h"
#include "retime/back_end_retimer.h"
#include "retime/front_end_retimer.h"
#include "retime/work_trace.h"

namespace edflow::retime {

// The IP's timing parameters the re-timer covers, and the structure they
// are applied to: filled from the platform's configuration (the trace's
// key fixes what is not covered; davis::chain_params).
struct ChainParams {
  pe::SfastTiming sfast;
  pe::AbmofTiming abmof;
  pe::EdflowFifoDepths fifo;
  std::array<int, 3> npc{1, 1, 1};    // match.npc
  std::array<int, 3> block{1, 1, 1};  // match.block
  int scales = 3;              // abmof.scales
  uint64_t ports = 2;          // slice-RAM ports per access kind (memory.ports)
  bool reorder = true;         // abmof.timing.reorder: reOrderStream at scales 1 and 0
  davis::AerConfig aer;        // the front end's (front_end_retimer.h), which writes ip_input
};

// The whole IP and the back end re-timed (Retimed::report with the IP's
// FIFOs and PEs as well), or the first change.
Retimed retime_chain(const WorkTrace& t, const ChainParams& p, const BackEndParams& back);

}  // namespace edflow::retime
