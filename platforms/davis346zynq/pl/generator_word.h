// The 64-bit event word the PS pushes into eventsGeneratorViaFile in
// SD-card playback, as the public HLS source decodes it (SensorsINI/EDFLOW,
// eventsGeneratorViaFile): the jAER AEDAT 2.0 polarity address in bits
// 31:0 (x bits 21:12, y bits 30:22, polarity bit 11, custom data 10:0) and
// the timestamp, us, in bits 63:32. Plain functions, no SystemC.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

#include "common/event.h"

namespace edflow::davis {

inline constexpr unsigned kGenXShift = 12, kGenYShift = 22, kGenPolShift = 11;
inline constexpr uint32_t kGenXMask = 1023, kGenYMask = 511;

// Throws std::invalid_argument naming the event when it does not fit the
// word (x >= 1024, y >= 512, timestamp outside 32 bits of us).
inline uint64_t encode_generator_word(const Event& e, uint64_t index) {
  if (e.x > kGenXMask || e.y > kGenYMask || e.t_us < 0 || e.t_us > int64_t{0xFFFFFFFF})
    throw std::invalid_argument("SD card event " + std::to_string(index) + " (t " +
                                std::to_string(e.t_us) + " us, x " + std::to_string(e.x) + ", y " +
                                std::to_string(e.y) +
                                ") does not fit the eventsGeneratorViaFile word (x < 1024, y < 512, "
                                "t < 2^32 us)");
  const uint32_t addr = (uint32_t{e.y} << kGenYShift) | (uint32_t{e.x} << kGenXShift) |
                        (uint32_t{e.p ? 1u : 0u} << kGenPolShift);
  return (static_cast<uint64_t>(e.t_us) << 32) | addr;
}

inline Event decode_generator_word(uint64_t w) {
  const auto addr = static_cast<uint32_t>(w);
  Event e;
  e.x = static_cast<uint16_t>((addr >> kGenXShift) & kGenXMask);
  e.y = static_cast<uint16_t>((addr >> kGenYShift) & kGenYMask);
  e.p = static_cast<uint8_t>((addr >> kGenPolShift) & 1u);
  e.t_us = static_cast<int64_t>(w >> 32);
  return e;
}

// What reaches the generator's input register from the PS: an event word,
// or (mode_change) the news that the stream switch was written, which
// lets the switch re-read the play mode at that time (see
// multiplexer_state_machine.h).
struct GeneratorInput {
  uint64_t word = 0;
  bool mode_change = false;
};

}  // namespace edflow::davis
