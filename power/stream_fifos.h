// The HLS streams between the EDFLOW PEs as FPGA memory: each stream of
// depth x width mapped the way Vivado builds a FIFO (the rule below), so
// "can I halve this FIFO?" has an answer in LUTs and BRAM18K.
//
// The rule (a simplification of what Vivado HLS 2018 and synthesis do with
// hls::stream FIFOs; cite it as ours):
//  - depth <= 32: a shift-register FIFO, one SRLC32E (1 LUT) per bit;
//  - else, depth x width <= 8192 bits (half a RAMB18E1's 16 Kb of data):
//    distributed RAM, RAM64M in simple dual port (4 LUTs hold 64 words x 3
//    bits), ceil(depth/64) x ceil(width/3) x 4 LUTs. The limit is chosen so
//    that no as-built stream takes a block RAM, as Table 6.5's ABMOF 348
//    (exactly the slice RAMs) implies; the HLS estimate's 350 would put the
//    70-deep packet stream into 2 BRAM18K;
//  - else block RAM, RAMB18E1 primitives by the mapping of Tables 4.1/4.2
//    (models/memory/bram18k.h) in simple dual port (one write, one read).
// Each adds its read/write pointers (2 x ceil(log2 depth) FFs and as many
// LUTs) and a registered output (width FFs).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "power/resources.h"

namespace edflow::power {

enum class FifoKind { Srl, Lutram, Bram18k };
const char* fifo_kind_name(FifoKind k);

struct FifoMapping {
  FifoKind kind = FifoKind::Srl;
  Resources r;
};
FifoMapping map_fifo(int64_t depth, int width);

// The streams of one IP at the configured depths: name, depth, width.
struct StreamFifo {
  std::string name;
  int64_t depth = 0;
  int width = 0;
};
// SFAST's five internal streams and ABMOF's packet stream (sfast), and
// ABMOF's per-event streams and output (abmof), per scale built.
std::vector<StreamFifo> stream_fifos(const DesignConfig& cfg, bool abmof);

// The streams' cost at cfg's depths less their cost at the as-built depths:
// the fitted per-IP terms of resources.cpp hold the as-built FIFOs, so
// this is what a depth changes (0 at the defaults).
Resources stream_fifo_delta(const DesignConfig& cfg, bool abmof);

}  // namespace edflow::power
