// What a work trace records of one event leaving the EDFLOW IP (work_trace.h),
// as its decoder hands it to the re-timers.
#pragma once
#include <array>
#include <cstdint>

#include "sim/tick.h"

namespace edflow::retime {

// What the EDFLOW IP's PEs' cost formulas read of an event (sfast_cost.h,
// abmof_cost.h) and the decisions the IP took on it, as the packer finds
// them in its token.
struct IpWork {
  sim::Tick written = 0;        // into top.edflow.ip_input by the DAVIS controller
  bool pre_rotated = false;     // SFAST's rotation (preProcessStream)
  bool rotated = false;         // ABMOF's rotation (SliceRotator)
  bool corner_checked = false;  // finalCornerChecking's corner flag
  bool corner = false;          // the final one (combineOutputStream)
  bool matched = false;         // ABMOF's matching PEs ran for it
  bool skipped = false;         // DVSInterface skipped its flow (half full)
  uint8_t ring = 0;             // SFAST's outer ring size (0: a border event)
  std::array<uint16_t, 3> clears{};  // RWSlices' words cleared, per scale
};

// An input event that did not reach the IP: lost at the sensor (the AER
// backlog full) or skipped by the DVS state machine (the DVS FIFO full).
struct LostEvent {
  uint64_t index = 0;
  sim::Tick born = 0;
  uint8_t handshake = 0;  // the DVS state machine's (none at the sensor: 0)
  bool at_sensor = false;
};

struct WorkItem {
  sim::Tick written = 0;  // into the IP's output FIFO
  sim::Tick born = 0;     // left the sensor (the packer's latency and the host's)
  uint64_t index = 0;     // the input event's index (as the report counts drops)
  uint64_t wraps = 0;     // full wrap words before the event's words
  uint8_t words = 0;      // the event's words (1-7)
  uint8_t column = 0;     // index of its column word among them (0-3)
  bool slot_bound = false;
  uint8_t handshake = 0;  // AerHandshake of the DVS state machine
  IpWork ip;
  // The input events lost just before this one (index - lost .. index - 1).
  const LostEvent* lost = nullptr;
  uint32_t lost_n = 0;
};

}  // namespace edflow::retime
