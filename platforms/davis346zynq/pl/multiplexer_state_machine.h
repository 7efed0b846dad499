// The DAVIS controller's multiplexer state machine (thesis §5.3.3, Fig.
// 5.3): takes events from the DVS FIFO and hands them, one per cycle, to
// the x/y/ts/pol FIFO into the EDFLOW IPs. It pauses while that FIFO is
// above its programmable full level (edflow.fifo.ip_throttle, as built
// 1001), so a stall anywhere downstream (a slow USB link, a busy ABMOF)
// backs up into the DVS FIFO, where the DVS state machine drops events.
//
// Simplification: as built the USB FIFO's full flag throttles this state
// machine too; here it stalls the output packer instead, and the stall
// reaches this PE through the IP FIFOs (the order in which FIFOs fill is
// the same; the time the controller notices is later by their depth).
//
// With SD-card playback attached it is also the eventStreamSwitch in
// front of the IPs (thesis A.5 play mode; merged into this PE, which
// already writes the IPs' input FIFO): the play mode register
// (stream_switch.config) selects input 0, the DVS FIFO, or input 1, the
// events generator's output. The input not selected is not read: in
// playback the DVS FIFO fills and the DVS state machine drops events, as
// on the camera. The mode is read at each event's time. Blocked on the
// live input, the switch notices a change to playback at the next live
// event (that event waits, unread, for the switch back to live); blocked
// on the playback input, the PS's mode-change item wakes it at the write.
// The DAVIS controller's multiplexer makes the timestamps (§5.3.3): what
// reaches the IPs never goes back in time. An event older than the last one
// passed (the DVS FIFO's backlog after a playback, live events while a
// playback's timestamps ran ahead of real time) takes the last timestamp,
// and is counted (timestamps_clamped).
//
// It is also EVMUXDataToXYTSStream, which turns the FIFO's words into the
// x/y/ts/pol streams and publishes, as its AXI4-Lite status, how many row
// and column address words it took (hls_abmof eventFIFOtoStream main.cpp:
// status->rowNum, colNum): a column word per live event, a row word per
// event that opens a row group (the DVS state machine wrote one before it,
// aer_handshake.h). Only live events: playback joins after it, at the switch.
#pragma once
#include <optional>

#include "models/bus/dvs_event.h"
#include "models/pe/edflow_token.h"
#include "platforms/davis346zynq/pl/aer_handshake.h"
#include "platforms/davis346zynq/pl/events_generator.h"
#include "sim/pe.h"
#include "sim/timed_register.h"

namespace edflow::davis {

class MultiplexerStateMachine : public sim::Pe {
 public:
  SC_HAS_PROCESS(MultiplexerStateMachine);
  MultiplexerStateMachine(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
                          size_t throttle_level, sim::TimedFifo<bus::DvsEvent>& dvs_fifo,
                          pe::TokenFifo& ip_fifo, pe::TokenPool& tokens);

  // Before the run: adds input 1 (playback) and the play mode register.
  void attach_playback(sim::TimedFifo<PlaybackItem>& playback, sim::TimedRegister<uint32_t>& mode);
  // Before the run: the event mux's status registers, written at the time
  // each word is taken (event_mux.rows, event_mux.columns).
  void publish_address_words(sim::TimedRegister<uint64_t>& rows, sim::TimedRegister<uint64_t>& columns);

  uint64_t live_events() const { return live_.value(); }
  uint64_t playback_events() const { return playback_.value(); }
  // When the first played event entered the IPs (kNever: none did).
  sim::Tick first_playback_at() const { return first_playback_at_; }

 private:
  void run();
  void run_switch();
  bool playback_selected(sim::Tick t);
  bool next_live(bus::DvsEvent* e, sim::Tick* at);
  void forward(const bus::DvsEvent& e, sim::Tick at);
  void count_address_words(const bus::DvsEvent& e, sim::Tick at);

  size_t throttle_level_;
  sim::TimedFifo<bus::DvsEvent>& in_;
  pe::TokenFifo& out_;
  pe::TokenPool& tokens_;  // each event passed gets its record from here
  sim::TimedFifo<PlaybackItem>* playback_in_ = nullptr;
  sim::TimedRegister<uint32_t>* mode_ = nullptr;
  sim::TimedRegister<uint64_t>* rows_status_ = nullptr;
  sim::TimedRegister<uint64_t>* columns_status_ = nullptr;
  AerRowGroups row_groups_;  // of the live events taken: where a row word came first
  uint64_t row_words_ = 0, column_words_ = 0;
  std::optional<bus::DvsEvent> held_;  // a live event that came after a switch to playback
  sim::Tick held_at_ = 0;
  sim::Tick first_playback_at_ = sim::kNever;
  sim::Counter& throttled_;
  sim::Counter& live_;
  sim::Counter& playback_;
  sim::Counter& clamped_;
  int64_t last_ts_ = 0;
};

}  // namespace edflow::davis
