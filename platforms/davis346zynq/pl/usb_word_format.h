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
//
// A silence of any length is encoded: the timestamp counter keeps wrapping
// through it and each wrap word carries up to 4095 wraps (134 s), so a gap
// of g wraps takes ceil(g / 4095) wrap words, the full ones (0x7FFF) first.
// Those are counted, not stored: a replayable gap (up to 213 days) takes up
// to ~134 k of them.
class UsbWordPacker {
 public:
  static constexpr int kMaxWrapsPerWord = 0xFFF;
  static constexpr uint16_t kFullWrapWord = 0x7000 | kMaxWrapsPerWord;
  struct Words {
    // The words to send: `full_wraps` times kFullWrapWord, then w[0, n).
    uint64_t full_wraps = 0;
    std::array<uint16_t, 5> w{};
    uint8_t n = 0;
    uint8_t column = 0;  // index in w of the column word: the event itself
    uint64_t total() const { return full_wraps + n; }
    uint16_t at(uint64_t k) const { return k < full_wraps ? kFullWrapWord : w[k - full_wraps]; }
  };
  // with_result: append the word with `result` (the platform with EDFLOW
  // does). Not a std::optional: built on the stack and reloaded as one
  // register, it cost a store-forwarding stall on every event. Throws
  // std::runtime_error for a timestamp before the previous event's (a wrap
  // count cannot go back).
  Words pack(const Event& e, bool with_result, uint16_t result);

 private:
  [[noreturn]] void time_went_back(const Event& e) const;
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

 private:
  int64_t wraps_ = 0;
  uint16_t ts_ = 0;
  uint16_t row_ = 0;
  Event last_;
};

// Both are defined here so that they inline into the output packer's and
// the host's per-word loops (called once or more per event).
inline UsbWordPacker::Words UsbWordPacker::pack(const Event& e, bool with_result, uint16_t result) {
  Words out;
  auto put = [&out](uint16_t w) { out.w[out.n++] = w; };
  const int64_t wrap = e.t_us >> 15;
  const auto ts = static_cast<uint16_t>(e.t_us & 0x7FFF);
  if (!started_ || wrap != last_wrap_) {
    const int64_t gap = started_ ? wrap - last_wrap_ : wrap;
    if (gap < 0) time_went_back(e);
    out.full_wraps = static_cast<uint64_t>(gap / kMaxWrapsPerWord);
    if (const int64_t rest = gap % kMaxWrapsPerWord) put(static_cast<uint16_t>(0x7000 | rest));
    last_wrap_ = wrap;
  }
  if (!started_ || ts != last_ts_ || out.total()) put(static_cast<uint16_t>(0x8000 | ts));
  last_ts_ = ts;
  if (!started_ || e.y != last_row_) put(static_cast<uint16_t>(0x1000 | (e.y & 0xFFF)));
  last_row_ = e.y;
  out.column = out.n;
  put(static_cast<uint16_t>((e.p ? 0x3000 : 0x2000) | (e.x & 0xFFF)));
  if (with_result) put(static_cast<uint16_t>(0x6000 | (result & 0x7FF)));
  started_ = true;
  return out;
}

inline UsbWordDecoder::Decoded UsbWordDecoder::feed(uint16_t w) {
  Decoded d;
  if (w & 0x8000) {
    ts_ = w & 0x7FFF;
    return d;
  }
  switch ((w >> 12) & 0x7) {
    case 7: wraps_ += w & 0xFFF; break;
    case 1: row_ = w & 0xFFF; break;
    case 2:
    case 3:
      d.is_event = true;
      d.ev = Event{(wraps_ << 15) | ts_, static_cast<uint16_t>(w & 0xFFF), row_,
                   static_cast<uint8_t>(((w >> 12) & 0x7) == 3)};
      last_ = d.ev;
      break;
    case 6:
      d.is_result = true;
      d.ev = last_;
      d.result = w & 0x7FF;
      break;
    default: break;  // a code the packer never writes: nothing for the host
  }
  return d;
}

}  // namespace edflow::davis
