#include "platforms/davis346zynq/multiplexer_state_machine.h"

#include <stdexcept>
#include <string>

namespace edflow::davis {

MultiplexerStateMachine::MultiplexerStateMachine(const sc_core::sc_module_name& name,
                                                 const sim::ClockDomain& clk, const UsbConfig& cfg,
                                                 sim::TimedFifo<DvsEvent>& dvs_fifo,
                                                 sim::TimedFifo<bus::UsbWord>& usb_fifo)
    : Pe(name, clk),
      cfg_(cfg),
      in_(dvs_fifo),
      usb_(usb_fifo),
      words_(stat_group().counter("words", "words", "16-bit words written to the USB FIFO")),
      dropped_words_(stat_group().counter("dropped_words", "words",
                                          "words lost: USB FIFO full (usb.drop_when_full)")),
      throttled_(stat_group().counter("throttled_time", "ps",
                                      "time stopped because the USB FIFO was above its full "
                                      "level")) {
  SC_THREAD(run);
}

// The programmable full flag: wait until the USB FIFO is at or below its
// level (found exactly from the link's read times).
void MultiplexerStateMachine::wait_below_throttle() {
  const sim::Tick start = ready();
  const sim::Tick t = usb_.when_level_at_most(static_cast<size_t>(cfg_.throttle_level.get()), start);
  if (t == sim::kNever) throw std::runtime_error(std::string(name()) + ": USB link stopped reading");
  if (t > start) {
    throttled_ += t - start;
    local().advance_to(t);
  }
}

void MultiplexerStateMachine::run() {
  for (;;) {
    wait_below_throttle();
    auto e = accept(in_);
    if (!e) break;
    const auto words = packer_.pack(e->ev, std::nullopt);
    for (uint8_t k = 0; k < words.n; ++k) {
      bus::UsbWord w{words.w[k], k == words.column ? e->sensor_time : 0};
      if (cfg_.drop_when_full) {
        if (usb_.try_push(w, accepted_at() + cycles(k + 1))) ++words_; else ++dropped_words_;
      } else {
        emit(usb_, w, k + 1);
        ++words_;
      }
    }
    retire(words.n);
  }
  finish(usb_);
}

}  // namespace edflow::davis
