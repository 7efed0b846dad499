// The 16-bit words the DAVIS346Zynq sends to the host over USB (libcaer's
// DAVIS word layout, DESIGN.md "Sensor and USB side"):
//   1ttt tttt tttt tttt  timestamp, 15 bits of microseconds (sent when it changes)
//   0111 wwww wwww wwww  timestamp wrap: w wraps of 32.768 ms since the last
//   0001 0000 yyyy yyyy  row (y) address (sent when it changes)
//   001p 0000 xxxx xxxx  column (x) address, p = polarity (2: OFF, 3: ON); one event
//   0110 0rrr rrrr rrrr  EDFLOW result of the event before (11 bits; 0x7FF none)
// The result word's code (6) is this project's documented choice: the
// sources say only "a misc word with the 11-bit result".
#pragma once
#include <array>
#include <cstdint>

#include "common/event.h"

namespace edflow::davis {

inline constexpr uint16_t kNoResult = 0x7FF;

// Packs events into words, keeping the state the back end keeps (last
// timestamp, last row, wrap count).
class UsbWordPacker {
 public:
  static constexpr int kMaxWrapWords = 10;  // gaps up to 22 minutes
  struct Words {
    std::array<uint16_t, kMaxWrapWords + 5> w{};
    uint8_t n = 0;
    uint8_t column = 0;  // index of the column word: the event itself
  };
  // with_result: append the word with `result` (the platform with EDFLOW
  // does). Not a std::optional: built on the stack and reloaded as one
  // register, it cost a store-forwarding stall on every event.
  Words pack(const Event& e, bool with_result, uint16_t result);

 private:
  bool started_ = false;
  int64_t last_wrap_ = 0;
  uint16_t last_ts_ = 0;
  int last_row_ = -1;
};

// The host side: turns words back into events (and results).
class UsbWordDecoder {
 public:
  struct Decoded {
    bool is_event = false;   // a column word completed an event
    bool is_result = false;  // a result word for the previous event
    Event ev;
    uint16_t result = kNoResult;
  };
  Decoded feed(uint16_t word);
  uint64_t unknown_words() const { return unknown_; }

 private:
  int64_t wraps_ = 0;
  uint16_t ts_ = 0;
  uint16_t row_ = 0;
  uint64_t unknown_ = 0;
  Event last_;
};

}  // namespace edflow::davis
