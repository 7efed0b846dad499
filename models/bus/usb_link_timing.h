// The timing of the USB bulk IN link (models/bus/usb_bulk_link.h), as
// formulas the SystemC link and the re-timer (retime/) both use: each word
// costs 2 bytes at the sustained bandwidth, each packet a fixed protocol
// overhead, and a packet ends when the FIFO is empty or it is full.
#pragma once
#include <algorithm>
#include <cstddef>

#include "sim/tick.h"

namespace edflow::bus {

struct UsbLinkTiming {
  int max_packet_bytes = 1024;
  double bandwidth_mbyte_s = 40.0;  // sustained payload bandwidth
  int packet_overhead_bytes = 20;
};

// Picoseconds per byte at the sustained bandwidth (rounded).
inline sim::Tick usb_ps_per_byte(const UsbLinkTiming& t) {
  return static_cast<sim::Tick>(1e6 / t.bandwidth_mbyte_s + 0.5);
}
// One 16-bit word on the wire.
inline sim::Tick usb_word_time(sim::Tick ps_per_byte) { return 2 * ps_per_byte; }
// Words in a full packet: at least one (a limit below 2 bytes still sends each word).
inline size_t usb_packet_words(const UsbLinkTiming& t) {
  return std::max<size_t>(1, static_cast<size_t>(t.max_packet_bytes / 2));
}
// A packet whose last word went at `ready` reaches the host after the protocol overhead.
inline sim::Tick usb_packet_arrival(const UsbLinkTiming& t, sim::Tick ps_per_byte, sim::Tick ready) {
  return ready + static_cast<sim::Tick>(t.packet_overhead_bytes) * ps_per_byte;
}
// The packet ends after this word: it is full, or (asked only then) the FIFO is empty.
inline bool usb_packet_full(size_t words, size_t max_words) { return words >= max_words; }

}  // namespace edflow::bus
