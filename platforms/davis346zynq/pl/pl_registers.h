// The registers of the PL blocks around the EDFLOW IPs as the timed models
// see them (the EDFLOW IPs' own are pe::SfastRegisters/AbmofRegisters):
// written by the firmware and read by the PL, or published by the PL and
// polled by the firmware, each a sim::TimedRegister (exact across local
// times). Offsets and meanings: pl_register_desc.cpp.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "platforms/davis346zynq/pl/generator_word.h"
#include "platforms/davis346zynq/register_map.h"
#include "sim/timed_fifo.h"
#include "sim/timed_register.h"

namespace edflow::davis {

struct PlControlRegisters {
  // eventStreamSwitch 0x10: the play mode (kSwitchLive / kSwitchPlayback).
  sim::TimedRegister<uint32_t> play_source{"stream_switch.config", kSwitchLive};
  // eventStreamDuplicate 0x10: the display mode (kDisplayJaer/Vga/Mixed).
  sim::TimedRegister<uint32_t> display{"stream_duplicate.config", kDisplayJaer};
  // Its writes with their times, in order, for the VGA tap (vga_output.h).
  std::vector<std::pair<sim::Tick, uint32_t>> display_history;
  // EVMUXDataToXYTSStream status: row and column address words taken from
  // the DVS FIFO, written by the multiplexer (multiplexer_state_machine.h).
  sim::TimedRegister<uint64_t> mux_rows{"event_mux.rows", 0};
  sim::TimedRegister<uint64_t> mux_columns{"event_mux.columns", 0};
  // eventsGeneratorViaFile's input register (a one-deep FIFO written by the
  // PS), when SD-card playback is attached (Davis346Zynq::enable_playback);
  // the stream switch also posts its mode changes there.
  sim::TimedFifo<GeneratorInput>* generator_input = nullptr;
};

}  // namespace edflow::davis
