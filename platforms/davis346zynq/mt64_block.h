// The 64-bit Mersenne Twister of std::mt19937_64 (the parameters and the
// seeding of C++ [rand.eng.mers] and [rand.predef]), drawn a block at a
// time: the same numbers for the same seed, in the same order, but
// cheaper. libstdc++ regenerates the state one word at a time with a
// branch on each word's low bit (random: about every second one was
// mispredicted, ~4 % of a dense synthetic run) and tempers on every draw.
// Here the regeneration selects the xor with a mask instead and every
// loop has independent iterations, so that the compiler vectorises the
// regeneration and the tempering of all 312 words (with AVX2 where the
// CPU has it: 4 words an instruction); a draw is a load.
// tests/platform/stream_generator_test.cpp compares it with std::mt19937_64.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace edflow::davis {

class Mt64Block {
 public:
  static constexpr size_t kN = 312;  // state words (n)
  static constexpr size_t kM = 156;  // the middle word's offset (m)

  explicit Mt64Block(uint64_t value = 5489) { seed(value); }

  // std::mersenne_twister_engine::seed: x0 = value, x_i = f (x_{i-1} xor
  // (x_{i-1} >> 62)) + i; the first draw then regenerates the state.
  void seed(uint64_t value) {
    state_[0] = value;
    for (size_t i = 1; i < kN; ++i)
      state_[i] = 6364136223846793005ull * (state_[i - 1] ^ (state_[i - 1] >> 62)) + i;
    next_ = kN;
  }

  uint64_t operator()() {
    if (next_ == kN) [[unlikely]] refill();
    return out_[next_++];
  }

  // The draws left in the current block (regenerated first if none are),
  // for a caller that takes several in a loop: its index in a register,
  // where each operator() stored it back (the caller's stores may alias
  // it). take(k) then moves past the k it used.
  std::span<const uint64_t> block() {
    if (next_ == kN) [[unlikely]] refill();
    return std::span<const uint64_t>(out_).subspan(next_);
  }
  void take(size_t k) { next_ += k; }

  // Tests: regenerate with the build's baseline instructions even where
  // the CPU has AVX2 (both forms must draw the same numbers).
  static void use_avx2(bool on);

 private:
  // The state for the next kN draws, tempered into out_ (mt64_block.cpp).
  [[gnu::noinline]] void refill();

  std::array<uint64_t, kN> state_;
  std::array<uint64_t, kN> out_;
  size_t next_ = kN;
};

}  // namespace edflow::davis
