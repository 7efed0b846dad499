// ABMOF's per-event result word (HLS: feedbackAndCombineOutputStream): bits
// 10..0 = (ofx + 21) * 43 + (ofy + 21) for a valid vector, 0x7ff for no
// valid flow (or not a corner), 0x7fe for a slice rotation, which wins over
// a vector. Bits 16..11 of the 17-bit stream word are never assigned.
#pragma once
#include <cstdint>

namespace edflow::ref {

inline constexpr int kMaxFlow = 21;  // 4*3 + 2*3 + 3: the largest |ofx|, |ofy|
inline constexpr uint16_t kWordNoFlow = 0x7ff;
inline constexpr uint16_t kWordRotation = 0x7fe;

inline uint16_t encode_result_word(bool rotation, bool valid, int ofx, int ofy) {
  if (rotation) return kWordRotation;
  if (!valid) return kWordNoFlow;
  return static_cast<uint16_t>(((ofx + kMaxFlow) * (2 * kMaxFlow + 1) + (ofy + kMaxFlow)) & 0x7ff);
}

struct DecodedWord {
  bool rotation = false;
  bool valid = false;
  int ofx = 0, ofy = 0;
};

inline DecodedWord decode_result_word(uint16_t word) {
  DecodedWord d;
  word &= 0x7ff;
  if (word == kWordRotation) {
    d.rotation = true;
  } else if (word != kWordNoFlow) {
    d.valid = true;
    d.ofx = word / (2 * kMaxFlow + 1) - kMaxFlow;
    d.ofy = word % (2 * kMaxFlow + 1) - kMaxFlow;
  }
  return d;
}

}  // namespace edflow::ref
