// The re-timer of the front end (issue 22): the sensor replay, the AER
// request backlog (top.aer_requests), the DAVIS controller's DVS state
// machine, its DVS FIFO and the multiplexer, replayed from a work trace
// (version 3: each event's AER handshake and the events lost before the
// IP) for other values of kFrontCovered. It feeds the chain re-timer
// (chain_retimer.h): for each event reaching the IP, the time the
// multiplexer writes it into top.edflow.ip_input, found from that FIFO's
// re-timed reads.
//
// Each PE follows its SystemC model's steps (sensor_replay.cpp,
// dvs_state_machine.cpp, multiplexer_state_machine.cpp) by the rules of
// sim/pe_rules.h and sim/fifo_timing.h, with the handshake cycles of
// aer_handshake.h. Events go one after another through the whole front end
// and the chain: each FIFO question (is the backlog full, is the DVS FIFO
// at its full level, is the IP input above its full level) reads only
// earlier events' times, all known by then.
//
// Where timing would change the function it stops at the first such event
// (Change): an event lost at the sensor or skipped by the DVS state
// machine that the recorded run did not lose there, or one it lost that
// would now pass.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "platforms/davis346zynq/pl/aer_handshake.h"
#include "platforms/davis346zynq/platform_config.h"
#include "retime/back_end_retimer.h"
#include "retime/retimed_fifo.h"
#include "retime/retimed_pe.h"
#include "retime/work_trace.h"
#include "sim/first_occurrence.h"

namespace edflow::retime {

// The report FIFOs the front end re-times.
inline constexpr const char* kAerFifo = "top.aer_requests";
inline constexpr const char* kDvsFifo = "top.davis_controller.dvs_fifo";


class FrontEnd {
 public:
  using Fifo = RetimedFifo<sim::TimesOnly>;
  // throttle: the multiplexer's full level on the IP input
  // (edflow.fifo.ip_throttle); period: the PL clock's.
  FrontEnd(const WorkTrace& t, const davis::AerConfig& aer, size_t throttle, sim::Tick period);

  // Event `it` (and those lost before it) through the front end: the time
  // the multiplexer wrote it into ip_input (written there), or nullopt at
  // a change (changed()).
  std::optional<sim::Tick> event(const WorkItem& it, Fifo& ip_input);
  // The trace is over: the events lost after the last record.
  bool finish();
  // After the chain's last read of ip_input: the multiplexer's pause before
  // it found the DVS FIFO closed (its loop pauses before each accept).
  void last_pause(const Fifo& ip_input);
  const std::optional<Change>& changed() const { return changed_; }

  // Its FIFOs, PEs, statistics and drops into the report `r` of a run
  // ending at `end`; the last time a front FIFO was touched.
  void report(nlohmann::json& r, sim::Tick end);
  sim::Tick last_time() const;

 private:
  // The sensor's step; false: the event is lost at the sensor.
  bool sensor(sim::Tick born);
  // The DVS state machine's step; false: skipped (DVS FIFO full).
  bool dvs(uint64_t index, uint8_t handshake);
  bool lost(const LostEvent& l);
  bool change(uint64_t index, const std::string& place, const std::string& why);

  const WorkTrace& t_;
  sim::Tick period_;
  davis::AerCycles cycles_;
  size_t full_level_, throttle_;
  Fifo aer_, dvs_fifo_;
  RetimedPe sensor_, dvs_sm_, mux_;
  uint64_t sensor_lost_ = 0, dvs_dropped_ = 0, row_words_ = 0, col_words_ = 0, live_ = 0;
  sim::Tick throttled_ = 0;
  sim::FirstOccurrence first_sensor_loss_, first_dvs_drop_;
  std::optional<Change> changed_;
  uint64_t next_index_ = 0;
};

}  // namespace edflow::retime
