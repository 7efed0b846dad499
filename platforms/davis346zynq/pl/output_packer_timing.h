// The timing of the output packer (output_packer.h), as formulas the
// SystemC packer and the re-timer (retime/) both use: word k of an event
// leaves k + 1 cycles after the event was accepted, and the next event
// enters max(3, words) cycles after it (II 3, one word per cycle).
#pragma once
#include <algorithm>
#include <cstdint>

namespace edflow::davis {

inline uint64_t packer_word_cycles(uint64_t k) { return k + 1; }
inline uint64_t packer_ii_cycles(uint64_t words) { return std::max<uint64_t>(3, words); }

}  // namespace edflow::davis
