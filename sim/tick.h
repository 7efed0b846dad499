// Simulated time as integers, without the SystemC kernel: what the timing
// rules (sim/fifo_timing.h) and the re-timer need of sim/time.h.
#pragma once
#include <cstdint>
#include <limits>

namespace edflow::sim {

using Tick = uint64_t;  // picoseconds
inline constexpr Tick kNever = std::numeric_limits<Tick>::max();
inline constexpr Tick kPsPerUs = 1'000'000;

}  // namespace edflow::sim
