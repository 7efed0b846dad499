#include "power/stream_fifos.h"

#include <bit>

#include "models/memory/bram18k.h"

namespace edflow::power {

const char* fifo_kind_name(FifoKind k) {
  return k == FifoKind::Srl ? "srl" : k == FifoKind::Lutram ? "lutram" : "bram18k";
}

static int64_t ceil_div(int64_t a, int64_t b) { return (a + b - 1) / b; }

FifoMapping map_fifo(int64_t depth, int width) {
  FifoMapping m;
  const double pointers = 2.0 * std::bit_width(static_cast<uint64_t>(depth));
  if (depth <= 32) {
    m.kind = FifoKind::Srl;
    m.r.lut = width;
  } else if (depth * width <= 8192) {
    m.kind = FifoKind::Lutram;
    m.r.lut = static_cast<double>(ceil_div(depth, 64) * ceil_div(width, 3) * 4);
  } else {
    m.kind = FifoKind::Bram18k;
    m.r.bram18k = memory::map_to_bram18k(depth, width, memory::PortMode::SimpleDual).primitives();
  }
  m.r.lut += pointers;
  m.r.ff += pointers + width;
  return m;
}

// Widths are assumptions from what each stream carries (the HLS element
// types are not all public): an event packet of x, y, timestamp and
// polarity with its flags in 64 bits; a per-event result (select bit,
// initial offset, SAD and offset of a minimum, block SAD) in 32 bits; the
// output word in 16 bits.
constexpr int kPacketBits = 64, kPerEventBits = 32, kOutputBits = 16;

std::vector<StreamFifo> stream_fifos(const DesignConfig& cfg, bool abmof) {
  std::vector<StreamFifo> out;
  if (!abmof) {
    for (const char* n : {"pre_to_rw", "rw_to_rank", "rank_to_detect", "detect_to_check", "check_to_combine"})
      out.push_back({std::string("sfast.") + n, cfg.sfast_stream_depth, kPacketBits});
    out.push_back({"abmof_input", cfg.abmof_input_depth, kPacketBits});
    return out;
  }
  out.push_back({"abmof.select", cfg.abmof_event_depth, kPerEventBits});
  out.push_back({"abmof.rotated", cfg.abmof_event_depth, kPerEventBits});
  for (int s = cfg.memory.scales - 1; s >= 0; --s)
    for (const char* n : {"col_sums", "block_sads", "of_ret", "offset"})
      if (s > 0 || std::string(n) != "offset")
        out.push_back({"abmof.s" + std::to_string(s) + "." + n, cfg.abmof_event_depth, kPerEventBits});
  out.push_back({"abmof_output", cfg.output_depth, kOutputBits});
  return out;
}

static Resources cost(const std::vector<StreamFifo>& fifos) {
  Resources r;
  for (const auto& f : fifos) r += map_fifo(f.depth, f.width).r;
  return r;
}

Resources stream_fifo_delta(const DesignConfig& cfg, bool abmof) {
  DesignConfig as_built = cfg;  // the same scales, the as-built depths
  const DesignConfig defaults;
  as_built.sfast_stream_depth = defaults.sfast_stream_depth;
  as_built.abmof_input_depth = defaults.abmof_input_depth;
  as_built.abmof_event_depth = defaults.abmof_event_depth;
  as_built.output_depth = defaults.output_depth;
  const Resources now = cost(stream_fifos(cfg, abmof)), then = cost(stream_fifos(as_built, abmof));
  return {now.lut - then.lut, now.ff - then.ff, now.bram18k - then.bram18k, now.dsp - then.dsp};
}

}  // namespace edflow::power
