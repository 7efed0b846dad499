#include "platforms/davis346zynq/pl/output_packer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "platforms/davis346zynq/pl/output_packer_timing.h"
#include "reference/golden_row.h"
#include "retime/token_work.h"
#include "sim/trace_hub.h"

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
  // The usb.* parameters are fixed for a run (set before the platform is
  // built): read once here, not through cfg_ per word, where every counter
  // store in emit() made the compiler reload cfg_ and the flag behind it.
  const bool drop = cfg_.drop_when_full;
  const auto throttle = static_cast<size_t>(cfg_.throttle_level.get());
  for (;;) {
    if (!drop) {
      throttled_ += pause_until_level_at_most(usb_, throttle);
    }
    auto ref = accept(in_);
    if (!ref) break;
    const pe::EdflowToken* tok = ref->get();  // the event's record, back to its pool after this event
    const sim::Tick born = tok->e.sensor_time;
    flow_latency_.sample(accepted_at() - born);
    if (tap_) tap_(*tok, accepted_at());
    if (rows_) ref::write_golden_row(rows_, static_cast<int64_t>(tok->e.index), tok->corner, &tok->result);
    const auto words = packer_.pack(tok->e.ev, with_result_, tok->result.word);
    if (work_) [[unlikely]]
      work_->add(in_.written_at(in_.popped() - 1), accepted_at(), born, tok->e.index, words.full_wraps, words.n,
                 words.column, retime::ip_work(*tok));
    // Word k leaves k + 1 cycles after the event was accepted (emit): the
    // full wrap words of a long silence first (none in a busy stream).
    const uint64_t wraps = words.full_wraps, n = wraps + words.n;
    const auto send = [&](uint64_t k, uint16_t word, sim::Tick stamp) {
      const bus::UsbWord w{word, stamp};
      const sim::Tick at = accepted_at() + cycles(packer_word_cycles(k));
      if (!drop) {
        emit(usb_, w, packer_word_cycles(k));
      } else if (usb_.try_push(w, at)) {  // an output, as emit's; a dropped word is none
        ++words_;
        output_at(usb_.written_at(usb_.pushed() - 1));
      } else {
        ++dropped_words_;
        first_drop_.note(at, tok->e.index);
        sim::trace_instant(name(), "usb_fifo_full", at, tok->e.index);
      }
    };
    for (uint64_t k = 0; k < wraps; ++k) send(k, UsbWordPacker::kFullWrapWord, 0);
    for (unsigned k = 0; k < words.n; ++k) send(wraps + k, words.w[k], k == words.column ? born : 0);
    if (!drop) words_ += n;
    retire(packer_ii_cycles(n));
  }
  finish(usb_);
}

}  // namespace edflow::davis
