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

// High-speed USB divides time into 125 us microframes (thesis A.4).
inline constexpr sim::Tick kUsbMicroframe = 125 * sim::kPsPerUs;

// The 8-byte SETUP packet of a control transfer (USB 2.0 §9.3).
struct UsbSetupPacket {
  uint8_t bm_request_type = 0;  // bit 7: device-to-host; bits 6:5: 2 = vendor
  uint8_t b_request = 0;
  uint16_t w_value = 0;
  uint16_t w_index = 0;
  uint16_t w_length = 0;
};

// How the device ends a transaction: ACK, or STALL for a request it does
// not support (thesis Table A.2).
enum class UsbHandshake { Ack, Stall };
inline const char* to_string(UsbHandshake h) { return h == UsbHandshake::Ack ? "ACK" : "STALL"; }

// USB 2.0 high-speed bulk endpoints carry at most 512-byte packets.
inline constexpr int kUsb2HighSpeedBulkMaxPacket = 512;

class UsbHost {
 public:
  virtual ~UsbHost() = default;
  // A bulk IN packet arrived completely at time `arrival`.
  virtual void on_packet(std::span<const UsbWord> words, sim::Tick arrival) = 0;
};

}  // namespace edflow::bus
