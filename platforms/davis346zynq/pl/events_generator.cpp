#include "platforms/davis346zynq/pl/events_generator.h"

namespace edflow::davis {

EventsGeneratorViaFile::EventsGeneratorViaFile(const sc_core::sc_module_name& name,
                                               const sim::ClockDomain& clk,
                                               sim::TimedFifo<GeneratorInput>& in,
                                               sim::TimedFifo<PlaybackItem>& out)
    : Pe(name, clk),
      in_(in),
      out_(out),
      events_(stat_group().counter("events", "events", "events generated from PS words")),
      overwritten_(stat_group().counter("events_overwritten", "events",
                                        "events lost: the PS wrote the next word before the "
                                        "core took this one")) {
  SC_THREAD(run);
}

void EventsGeneratorViaFile::emit_item(const GeneratorInput& w) {
  PlaybackItem item;
  item.mode_change = w.mode_change;
  if (!w.mode_change) {
    // Indices count the played events: in a playback-only run they are the
    // events' positions in the file, as the sensor's are in a live run.
    item.e = bus::DvsEvent{decode_generator_word(w.word), events_.value(), accepted_at()};
    ++events_;
  }
  emit(out_, std::move(item), 1);
  retire(1);
}

void EventsGeneratorViaFile::run() {
  auto w = in_.pop(ready());
  while (w) {
    start_item_at(w->time);
    // A later event word already in the register by now replaced this one.
    std::optional<sim::TimedFifo<GeneratorInput>::Popped> next;
    while (!w->item.mode_change && !in_.empty_at_reader(accepted_at())) {
      next = in_.pop(accepted_at());
      if (!next || next->item.mode_change) break;
      ++overwritten_;
      w.emplace(std::move(next->item), next->time);
      next.reset();
    }
    emit_item(w->item);
    if (next) w.emplace(std::move(next->item), next->time);
    else w = in_.pop(ready());
  }
  finish(out_);
}

}  // namespace edflow::davis
