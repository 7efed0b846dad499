// The registers of the PL blocks around the EDFLOW IPs as the timed models
// see them (the EDFLOW IPs' own are pe::SfastRegisters/AbmofRegisters):
// written by the firmware and read by the PL, or published by the PL and
// polled by the firmware, each a sim::TimedRegister (exact across local
// times). Offsets and meanings: register_map.cpp.
#pragma once
#include <cstdint>
#include <deque>
#include <utility>

#include "platforms/davis346zynq/register_map.h"
#include "sim/timed_register.h"

namespace edflow::davis {

struct PlControlRegisters {
  // eventStreamSwitch 0x10: the play mode (kSwitchLive / kSwitchPlayback).
  sim::TimedRegister<uint32_t> play_source{"stream_switch.config", kSwitchLive};
  // eventStreamDuplicate 0x10: the display mode (kDisplayJaer/Vga/Mixed).
  sim::TimedRegister<uint32_t> display{"stream_duplicate.config", kDisplayJaer};
  // EVMUXDataToXYTSStream status: row and column address words seen.
  sim::TimedRegister<uint64_t> mux_rows{"event_mux.rows", 0};
  sim::TimedRegister<uint64_t> mux_columns{"event_mux.columns", 0};
  // eventsGeneratorViaFile: the 64-bit event words the PS pushed, with the
  // time each push completed, in order, for the PL generator to replay.
  std::deque<std::pair<sim::Tick, uint64_t>> generated;
};

}  // namespace edflow::davis
