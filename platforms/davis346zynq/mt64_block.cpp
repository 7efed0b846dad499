#include "platforms/davis346zynq/mt64_block.h"

namespace edflow::davis {
namespace {

constexpr size_t kN = Mt64Block::kN, kM = Mt64Block::kM;

// One step of the recurrence for word i: its top 33 bits and the next
// word's low 31 (r = 31), shifted right once, xor a if the low bit is set.
inline uint64_t twist(uint64_t xi, uint64_t xnext) {
  const uint64_t y = (xi & 0xFFFFFFFF80000000ull) | (xnext & 0x7FFFFFFFull);
  return (y >> 1) ^ ((0 - (y & 1)) & 0xB5026F5AA96619E9ull);
}

// Word i is made from the old words i and i+1 and word i+m: old for
// i < n-m, already new (m words back) after, so each loop's iterations are
// independent. Then the tempering (u, d, s, b, t, c, l).
[[gnu::always_inline]] inline void regenerate(uint64_t* x, uint64_t* out) {
  for (size_t i = 0; i < kN - kM; ++i) x[i] = x[i + kM] ^ twist(x[i], x[i + 1]);
  for (size_t i = kN - kM; i < kN - 1; ++i) x[i] = x[i - (kN - kM)] ^ twist(x[i], x[i + 1]);
  x[kN - 1] = x[kM - 1] ^ twist(x[kN - 1], x[0]);
  for (size_t i = 0; i < kN; ++i) {
    uint64_t z = x[i];
    z ^= (z >> 29) & 0x5555555555555555ull;
    z ^= (z << 17) & 0x71D67FFFEDA60000ull;
    z ^= (z << 37) & 0xFFF7EEE000000000ull;
    out[i] = z ^ (z >> 43);
  }
}

// The same loops compiled twice: for the build's baseline (SSE2, 2 words
// an instruction) and for AVX2 (4).
void regenerate_base(uint64_t* x, uint64_t* out) { regenerate(x, out); }
[[gnu::target("avx2")]] void regenerate_avx2(uint64_t* x, uint64_t* out) { regenerate(x, out); }

bool have_avx2 = __builtin_cpu_supports("avx2");

}  // namespace

void Mt64Block::use_avx2(bool on) { have_avx2 = on && __builtin_cpu_supports("avx2"); }

void Mt64Block::refill() {
  if (have_avx2) regenerate_avx2(state_.data(), out_.data());
  else regenerate_base(state_.data(), out_.data());
  next_ = 0;
}

}  // namespace edflow::davis
