// eventsGeneratorViaFile (HLS IP at 0x43C10000): turns each 64-bit word the
// PS writes into its ap_vld input register into one event on its x/y/ts/pol
// streams, which go to input 1 of the stream switch (SD-card playback,
// thesis A.5). The input is a register, not a FIFO: a word the PS writes
// before the core took the previous one replaces it, and the earlier event
// is lost ("overwritten"). Modelled as a queue of the PS's writes with their
// times, from which the core, when it is ready at t, takes the latest word
// written by t and counts the earlier ones lost (so the PS never waits for
// the PL, as an AXI4-Lite write to the register does not).
//
// Timing (assumption: the HLS core decodes and writes its five streams in
// one pipelined call): II 1 cycle, latency 1 cycle. Events carry the
// file's timestamp (as built: tsStreamOut takes bits 63:32 unchanged); their
// sensor time is when the generator emitted them.
#pragma once
#include "models/bus/dvs_event.h"
#include "platforms/davis346zynq/pl/generator_word.h"
#include "sim/pe.h"

namespace edflow::davis {

// An event of the playback path, or the stream switch's mode-change news.
struct PlaybackItem {
  bus::DvsEvent e;
  bool mode_change = false;
};

class EventsGeneratorViaFile : public sim::Pe {
 public:
  SC_HAS_PROCESS(EventsGeneratorViaFile);
  EventsGeneratorViaFile(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
                         sim::TimedFifo<GeneratorInput>& in, sim::TimedFifo<PlaybackItem>& out);

  uint64_t events() const { return events_.value(); }
  uint64_t overwritten() const { return overwritten_.value(); }

 private:
  void run();
  void emit_item(const GeneratorInput& w);
  sim::TimedFifo<GeneratorInput>& in_;
  sim::TimedFifo<PlaybackItem>& out_;
  sim::Counter& events_;
  sim::Counter& overwritten_;
};

}  // namespace edflow::davis
