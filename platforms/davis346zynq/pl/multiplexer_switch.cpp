// The multiplexer state machine as the eventStreamSwitch (SD-card playback
// attached; multiplexer_state_machine.h). In its own file so that the live
// loop's file has one read of the DVS FIFO, which the compiler then inlines
// there (with this file's pop() beside it, the read was an out-of-line call
// per event).
#include "platforms/davis346zynq/pl/multiplexer_state_machine.h"
#include "platforms/davis346zynq/register_map.h"

namespace edflow::davis {

bool MultiplexerStateMachine::playback_selected(sim::Tick t) {
  return (mode_->read(t) & 1u) == kSwitchPlayback;
}

void MultiplexerStateMachine::forward(const bus::DvsEvent& e, sim::Tick at) {
  start_item_at(at);
  pe::TokenRef tok = tokens_.make();
  tok->e = e;
  if (tok->e.ev.t_us < last_ts_) {
    tok->e.ev.t_us = last_ts_;
    ++clamped_;
  }
  last_ts_ = tok->e.ev.t_us;
  emit(out_, std::move(tok), 1);
  retire(1);
}

// The next event of input 0 (the held one first); false when it is over.
bool MultiplexerStateMachine::next_live(bus::DvsEvent* e, sim::Tick* at) {
  if (held_) {
    *e = *held_;
    *at = std::max(held_at_, ready());
    held_.reset();
    return true;
  }
  auto p = in_.pop(ready());
  if (!p) return false;
  *e = p->item;
  *at = p->time;
  return true;
}

void MultiplexerStateMachine::run_switch() {
  bool live_open = true, playback_open = true;
  while (live_open || playback_open) {
    throttled_ += pause_until_level_at_most(out_, throttle_level_);
    // Input 1 while selected, and once input 0 is over (a mode change can
    // then only come through input 1).
    if (playback_open && (!live_open || playback_selected(ready()))) {
      auto p = playback_in_->pop(ready());
      if (!p) {
        playback_open = false;
        continue;
      }
      if (p->item.mode_change) {  // re-read the mode from the write on
        local().advance_to(p->time);
        continue;
      }
      if (first_playback_at_ == sim::kNever) first_playback_at_ = p->time;
      forward(p->item.e, p->time);
      ++playback_;
      continue;
    }
    bus::DvsEvent e;
    sim::Tick at = 0;
    if (!next_live(&e, &at)) {
      live_open = false;
      continue;
    }
    if (playback_open && playback_selected(at)) {  // switched while waiting
      held_ = e;
      held_at_ = at;
      local().advance_to(at);
      continue;
    }
    count_address_words(e, at);
    forward(e, at);
    ++live_;
  }
  finish(out_);
}

}  // namespace edflow::davis
