#include "models/bus/usb_bulk_link.h"

#include "common/finding_registry.h"

#include <fmt/format.h>

#include <algorithm>

namespace edflow::bus {

UsbBulkLink::UsbBulkLink(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
                         const UsbLinkTiming& timing, sim::TimedFifo<UsbWord>& fifo,
                         UsbHost& host, FindingSink findings)
    : Pe(name, clk),
      timing_(timing),
      fifo_(fifo),
      host_(host),
      findings_(std::move(findings)),
      ps_per_byte_(usb_ps_per_byte(timing)),
      packets_(stat_group().counter("packets", "packets", "bulk IN packets sent")),
      bytes_(stat_group().counter("bytes", "bytes", "payload bytes sent")),
      oversize_(stat_group().counter("oversize_packets", "packets",
                                     "packets above the USB 2.0 high-speed bulk limit (512 B)")),
      packet_bytes_(stat_group().distribution("packet_bytes", "bytes", "payload per packet")) {
  stat_group().declare_power({"usb", -1, {{"bytes", "usb_byte", ""}, {"packets", "usb_packet", ""}}, ""});
  packet_.resize(usb_packet_words(timing));
  accepted_.resize(packet_.size());
  SC_THREAD(run);
}

void UsbBulkLink::end_packet(size_t words) {
  const size_t n = words * 2;
  ++packets_;
  bytes_ += n;
  packet_bytes_.sample(n);
  // The packet is on the wire for its payload plus the protocol overhead.
  const sim::Tick arrival = usb_packet_arrival(timing_, ps_per_byte_, ready());
  if (n > static_cast<size_t>(kUsb2HighSpeedBulkMaxPacket)) {
    ++oversize_;
    if (findings_)
      findings_({finding_info("usb.packet_exceeds_usb2_bulk_max").code, name(),
                 finding_message("usb.packet_exceeds_usb2_bulk_max", fmt::arg("bytes", n),
                                 fmt::arg("usb2_max", kUsb2HighSpeedBulkMaxPacket),
                                 fmt::arg("as_built_max", timing_.max_packet_bytes)),
                 static_cast<int64_t>(arrival / sim::kPsPerUs), -1, 1});
  }
  host_.on_packet(std::span<const UsbWord>(packet_.data(), words), arrival);
  for (size_t k = 0; k < words; ++k) output_at(arrival, accepted_[k]);
  local().advance_to(arrival);
}

void UsbBulkLink::run() {
  // The packet's words go into a buffer of the packet's size limit, counted
  // in a local: a vector's push_back and size() were a capacity test and a
  // subtract and shift per word, with their fields reloaded after every
  // store of the FIFO and the statistics.
  const size_t max_words = packet_.size();
  const sim::Tick word_time = usb_word_time(ps_per_byte_);
  UsbWord* const buf = packet_.data();
  size_t n = 0;
  for (;;) {
    // The words in the FIFO, at once: the per-word take and retire kept
    // their fields in memory (~118 instructions per word). A packet's
    // first word needs only to be in the FIFO, each further one written
    // by the time it could go. accept() takes what the run leaves (a
    // wait, a sync, the FIFO's accounting) and ends the stream.
    const size_t k = accept_run(fifo_, buf + n, max_words - n, word_time, n == 0);
    if (k) {
      // Their accepts: the FIFO's read times of the run (their slots are not
      // reused yet: no other process ran since).
      for (uint64_t i = fifo_.popped() - k; i < fifo_.popped(); ++i) accepted_[n++] = fifo_.read_at(i);
    } else {
      auto w = accept(fifo_);
      if (!w) break;
      accepted_[n] = accepted_at();
      buf[n++] = *w;
      retire_after(word_time);
    }
    if (usb_packet_full(n, max_words) || fifo_.empty_at_reader(ready())) {
      end_packet(n);
      n = 0;
    }
  }
  if (n) end_packet(n);
  finish();
}

}  // namespace edflow::bus
