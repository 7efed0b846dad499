// The back end of the DAVIS346Zynq (DESIGN.md "Sensor and USB side"): per
// event it writes a timestamp word (when changed), a row word (when
// changed), a column word and, with EDFLOW, a word with the 11-bit result
// into the USB FIFO, at most one word per cycle and at least 3 cycles per
// event (II 3). It pauses while the USB FIFO is above its programmable
// full level; with usb.drop_when_full it drops words instead of stalling.
#pragma once
#include <functional>
#include <cstdio>

#include "models/bus/usb_types.h"
#include "models/pe/edflow_token.h"
#include "platforms/davis346zynq/platform_config.h"
#include "platforms/davis346zynq/pl/usb_word_format.h"
#include "retime/work_trace.h"
#include "sim/first_occurrence.h"
#include "sim/pe.h"

namespace edflow::davis {

class OutputPacker : public sim::Pe {
 public:
  SC_HAS_PROCESS(OutputPacker);
  OutputPacker(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
               const UsbConfig& cfg, bool with_result, pe::TokenFifo& in,
               sim::TimedFifo<bus::UsbWord>& usb_fifo);

  uint64_t words_dropped() const { return dropped_words_.value(); }
  const sim::FirstOccurrence& first_drop() const { return first_drop_; }
  // Writes one row per event in the golden layout
  // (i,sfast_corner,abmof_word,rotation,valid,ofx,ofy) to `rows`.
  void record_rows(std::FILE* rows) { rows_ = rows; }
  // Called with each event leaving the IPs and the time it does (the
  // stream duplicate's VGA output, vga_output.h).
  void set_tap(std::function<void(const pe::EdflowToken&, sim::Tick)> tap) { tap_ = std::move(tap); }
  const sim::Distribution& flow_latency() const { return flow_latency_; }
  // Records every event it takes into w (run --record-work), before the run.
  void record_work(retime::WorkTraceWriter* w) { work_ = w; }

 private:
  void run();

  const UsbConfig& cfg_;
  bool with_result_;
  pe::TokenFifo& in_;
  sim::TimedFifo<bus::UsbWord>& usb_;
  UsbWordPacker packer_;
  std::FILE* rows_ = nullptr;
  retime::WorkTraceWriter* work_ = nullptr;
  std::function<void(const pe::EdflowToken&, sim::Tick)> tap_;
  sim::Counter& words_;
  sim::Counter& dropped_words_;
  sim::Counter& throttled_;
  sim::Distribution& flow_latency_;
  sim::FirstOccurrence first_drop_;
};

}  // namespace edflow::davis
