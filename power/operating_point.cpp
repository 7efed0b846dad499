#include "power/operating_point.h"

#include <algorithm>
#include <cmath>

namespace edflow::power {

OperatingPoint busy_point() {
  OperatingPoint op;
  op.events_per_s = 10e6;
  op.corner_fraction = 0.10;
  return op;
}

OperatingPoint quiet_point() {
  OperatingPoint op;
  op.register_accesses_per_s = 0;
  return op;
}

ScaleEventWork abmof_scale_work(const DesignConfig& cfg, int scale, bool matched) {
  const double r = cfg.search_radius, n = 2 * r + 1;
  const double b = cfg.block(scale), P = cfg.npc(scale), c = b + 2 * r;
  ScaleEventWork w{};
  // rwSlices (reference ScaleWork): the event pixel's read-modify-write;
  // a matched event also reads RB and TB, 2 words each, per column; the
  // spare slice is cleared 2 words per loop step (1 step, or c when matched).
  w.words_read = 1 + (matched ? 4 * c : 0);
  w.words_written = 1;
  w.words_cleared = 2 * (matched ? c : 1);
  if (matched) {
    // ColSad computes ceil(b/P) x P columns (NPC padding) of n x n SADs of b pixels.
    w.sad_ops_computed = std::ceil(b / P) * P * b * n * n;
    w.adds = n * n * b;  // RowSummer: b column SADs into each block SAD
    w.compares = n * n;  // FindStreamMin
  }
  return w;
}

Activity operating_activity(const DesignConfig& cfg, const OperatingPoint& op) {
  Activity a;
  a.seconds = op.seconds;
  const double events = op.events_per_s * op.seconds;
  const double corners = events * op.corner_fraction;
  a.events_in = static_cast<uint64_t>(events);
  const memory::MultiscaleSliceMemory mem(cfg.memory);
  for (int s = 0; s < cfg.memory.scales; ++s) {
    const double prim = static_cast<double>(mem.abmof_scale(s).primitives_per_access());
    const auto idle = abmof_scale_work(cfg, s, false), busy = abmof_scale_work(cfg, s, true);
    const auto both = [&](double ScaleEventWork::*f) {
      return (events - corners) * (idle.*f) + corners * (busy.*f);
    };
    a.add("abmof.rw_slices", Action::BramRead, prim * both(&ScaleEventWork::words_read));
    a.add("abmof.rw_slices", Action::BramWrite, prim * both(&ScaleEventWork::words_written));
    a.add("abmof.rw_slices", Action::BramClear, prim * both(&ScaleEventWork::words_cleared));
    const double sads = both(&ScaleEventWork::sad_ops_computed);
    // The subtract is a DSP op, or (sad_in_dsp off) one more LUT op of about
    // the abs + accumulate's size (an upper bound: 5 of its 11 LUTs).
    a.add("abmof.col_sad", cfg.sad_in_dsp ? Action::SadDsp : Action::SadLut, sads);
    a.add("abmof.col_sad", Action::SadLut, sads);
    a.add("abmof.row_summer", Action::Add16, both(&ScaleEventWork::adds));
    a.add("abmof.find_stream_min", Action::Compare, both(&ScaleEventWork::compares));
    // Column streams RB/TB (2c items), column SADs and block SADs (n each).
    const double c = cfg.block(s) + 2.0 * cfg.search_radius, n = 2.0 * cfg.search_radius + 1;
    a.add("abmof.streams", Action::FifoPush, corners * (2 * c + 2 * n));
    a.add("abmof.streams", Action::FifoPop, corners * (2 * c + 2 * n));
  }
  // Per event ABMOF moves 8 stream items (x, y, ts, pol, control, slice
  // index, select, result) and SFAST 6 (its PE chain, DESIGN.md streams).
  a.add("abmof.streams", Action::FifoPush, 8 * events);
  a.add("abmof.streams", Action::FifoPop, 8 * events);
  a.add("sfast.streams", Action::FifoPush, 6 * events);
  a.add("sfast.streams", Action::FifoPop, 6 * events);
  // SFAST rwSAE: 7 steps reading 2 ring pixels each, the event pixel's
  // read-modify-write, one spare word cleared; StreakRanker ring^2 compares.
  const double sp = mem.sfast_ram() ? static_cast<double>(mem.sfast_ram()->primitives_per_access()) : 0;
  a.add("sfast.rw_sae", Action::BramRead, sp * events * (14 + 1));
  a.add("sfast.rw_sae", Action::BramWrite, sp * events);
  a.add("sfast.rw_sae", Action::BramClear, sp * events);
  a.add("sfast.streak_ranker", Action::Compare, events * cfg.sfast_ring * cfg.sfast_ring);
  a.add("aer", Action::AerHandshake, events * (1 + op.aer_row_words_per_event));
  a.add("aer", Action::FifoPush, events);  // the DVS event FIFO
  a.add("aer", Action::FifoPop, events);
  const double bytes = std::min(events * op.usb_bytes_per_event, op.usb_bandwidth_byte_s * op.seconds);
  a.add("usb", Action::UsbByte, bytes);
  a.add("usb", Action::UsbPacket, std::ceil(bytes / op.usb_packet_bytes));
  a.add("platform", Action::RegisterAccess, op.register_accesses_per_s * op.seconds);
  a.flow_vectors = static_cast<uint64_t>(corners);
  for (auto it = a.modules.begin(); it != a.modules.end();) {
    bool any = false;
    for (double v : it->second) any = any || v != 0;
    it = any ? std::next(it) : a.modules.erase(it);
  }
  return a;
}

}  // namespace edflow::power
