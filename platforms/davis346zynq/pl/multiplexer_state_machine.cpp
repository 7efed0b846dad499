#include "platforms/davis346zynq/pl/multiplexer_state_machine.h"


namespace edflow::davis {

MultiplexerStateMachine::MultiplexerStateMachine(const sc_core::sc_module_name& name,
                                                 const sim::ClockDomain& clk, size_t throttle_level,
                                                 sim::TimedFifo<bus::DvsEvent>& dvs_fifo,
                                                 pe::TokenFifo& ip_fifo, pe::TokenPool& tokens)
    : Pe(name, clk),
      throttle_level_(throttle_level),
      in_(dvs_fifo),
      out_(ip_fifo),
      tokens_(tokens),
      throttled_(stat_group().counter("throttled_time", "ps",
                                      "time paused: IP input FIFO above its full level")),
      live_(stat_group().counter("live_events", "events", "events passed from the DVS FIFO")),
      playback_(stat_group().counter("playback_events", "events",
                                     "events passed from the SD-card playback generator")),
      clamped_(stat_group().counter("timestamps_clamped", "events",
                                    "events older than the last one passed: given its timestamp")) {
  SC_THREAD(run);
}

void MultiplexerStateMachine::attach_playback(sim::TimedFifo<PlaybackItem>& playback,
                                              sim::TimedRegister<uint32_t>& mode) {
  playback_in_ = &playback;
  mode_ = &mode;
}

void MultiplexerStateMachine::publish_address_words(sim::TimedRegister<uint64_t>& rows,
                                                    sim::TimedRegister<uint64_t>& columns) {
  rows_status_ = &rows;
  columns_status_ = &columns;
  rows.bind_writer(local());
  columns.bind_writer(local());
}

void MultiplexerStateMachine::count_address_words(const bus::DvsEvent& e, sim::Tick at) {
  if (!columns_status_) return;
  if (row_groups_.next(e.ev.y, e.ev.t_us) == AerHandshake::new_row) rows_status_->write(++row_words_, at);
  columns_status_->write(++column_words_, at);
}

void MultiplexerStateMachine::run() {
  if (playback_in_) return run_switch();
  for (;;) {
    throttled_ += pause_until_level_at_most(out_, throttle_level_);
    auto e = accept(in_);
    if (!e) break;
    count_address_words(*e, accepted_at());
    pe::TokenRef tok = tokens_.make();
    tok->e = *e;
    pe::EdflowToken& rec = *tok;  // pooled: the record stays while the IP has it
    rec.ip_written = emit(out_, std::move(tok), 1);
    ++live_;
    retire(1);
  }
  finish(out_);
}

}  // namespace edflow::davis
