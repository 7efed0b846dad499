#include "platforms/davis346zynq/output_packer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "reference/golden_row.h"

namespace edflow::davis {

OutputPacker::OutputPacker(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
                           const UsbConfig& cfg, bool with_result,
                           pe::TokenFifo& in, sim::TimedFifo<bus::UsbWord>& usb_fifo)
    : Pe(name, clk),
      cfg_(cfg),
      with_result_(with_result),
      in_(in),
      usb_(usb_fifo),
      words_(stat_group().counter("words", "words", "16-bit words written to the USB FIFO")),
      dropped_words_(stat_group().counter("dropped_words", "words",
                                          "words lost: USB FIFO full (usb.drop_when_full)")),
      throttled_(stat_group().counter("throttled_time", "ps",
                                      "time paused: USB FIFO above its full level")),
      flow_latency_(stat_group().distribution("flow_latency", "cycles",
                                              "sensor to result output, per event",
                                              static_cast<double>(clk.period()))) {
  SC_THREAD(run);
}

void OutputPacker::run() {
  for (;;) {
    if (!cfg_.drop_when_full)
      throttled_ += pause_until_level_at_most(usb_, static_cast<size_t>(cfg_.throttle_level.get()));
    auto ref = accept(in_);
    if (!ref) break;
    const pe::EdflowToken* tok = ref->get();  // the event's record, back to its pool after this event
    flow_latency_.sample(accepted_at() - tok->e.sensor_time);
    if (tap_) tap_(*tok, accepted_at());
    if (rows_) ref::write_golden_row(rows_, static_cast<int64_t>(tok->e.index), tok->corner, &tok->result);
    const auto words = packer_.pack(tok->e.ev, with_result_, tok->result.word);
    for (uint8_t k = 0; k < words.n; ++k) {
      bus::UsbWord w{words.w[k], k == words.column ? tok->e.sensor_time : 0};
      if (cfg_.drop_when_full) {
        if (usb_.try_push(w, accepted_at() + cycles(k + 1))) ++words_; else ++dropped_words_;
      } else {
        emit(usb_, w, k + 1);
        ++words_;
      }
    }
    retire(std::max<uint64_t>(3, words.n));
  }
  finish(usb_);
}

}  // namespace edflow::davis
