// USB 2.0 bulk transfer types (thesis §5.3.5, Appendix A.4): the 16-bit
// words the device's FIFO holds, and the host interface that receives
// packets. End of packet is a first-class event (STYLE.md 11).
#pragma once
#include <cstdint>
#include <span>

#include "sim/time.h"

namespace edflow::bus {

struct UsbWord {
  uint16_t data = 0;
  sim::Tick born = 0;  // when the event behind this word left the sensor (0: none)
};

// USB 2.0 high-speed bulk endpoints carry at most 512-byte packets.
inline constexpr int kUsb2HighSpeedBulkMaxPacket = 512;

class UsbHost {
 public:
  virtual ~UsbHost() = default;
  // A bulk IN packet arrived completely at time `arrival`.
  virtual void on_packet(std::span<const UsbWord> words, sim::Tick arrival) = 0;
};

}  // namespace edflow::bus
