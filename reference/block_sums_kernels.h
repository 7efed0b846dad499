// Internal to the block-sum kernels (block_sums_*.cpp): the bit masks of
// RB and SA every x86 kernel counts from, and each kernel's entry point.
// The kernels share these inline helpers; each kernel file compiles them
// for its own instruction set (the target attribute of its callers).
#pragma once
#include <bit>
#include <cstdint>

#include "reference/block_sums.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__SSE2__) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define EDFLOW_BLOCK_SUMS_AVX2 1
#endif

#if defined(__SSE2__)
namespace edflow::ref::kernels {

#define EDFLOW_INLINE inline __attribute__((always_inline))

// The non-zero masks of RB, from which every kernel counts.
struct RefMasks {
  uint32_t ref_mask[MatchPatch::kMaxBlock];  // bit y: RB[kx][y] != 0, y < b
  // The overlap masks of kPack(b) columns side by side in one word (the sum
  // of their popcounts is the popcount of the word): RB columns g kPack ..
  uint64_t ref_packed[MatchPatch::kMaxBlock];
};

// ... and of SA, as the SSE2 and AVX2 kernels count them.
struct Masks : RefMasks {
  // bit y: SA[x][y + l] != 0, y < b: the TB window of y offset l; zero for
  // the columns past SA the packing below reaches.
  uint32_t tag_window[MatchPatch::kMaxArea + 3][kOffsets];
  // The TB windows of SA columns x, x + 1, .. in the fields of ref_packed.
  uint64_t tag_packed[MatchPatch::kMaxArea][kOffsets];
};


// Columns per packed overlap word: 2 x 32 bits, or 4 x 16 when b <= 16.
constexpr int pack_for(bool wide) { return wide ? 2 : 4; }

EDFLOW_INLINE __m128i load(const uint8_t* a) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(a)); }
EDFLOW_INLINE void store(uint8_t* a, __m128i v) { _mm_storeu_si128(reinterpret_cast<__m128i*>(a), v); }
// Bit j set where lane j of v is not zero.
EDFLOW_INLINE uint32_t nonzero_bits(__m128i v) {
  return ~static_cast<uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_setzero_si128()))) & 0xffffu;
}

// The packed overlap words of RB from ref_mask.
// kPack = pack_for(b > 16), a constant of each kernel (so the packing loops
// unroll).
template <int kPack>
EDFLOW_INLINE void pack_ref(int b, RefMasks* q) {
  constexpr int pack = kPack, width = 64 / pack;
  for (int g = 0; g * pack < b; ++g) {
    uint64_t r = 0;
    for (int j = 0; j < pack && g * pack + j < b; ++j) r |= uint64_t{q->ref_mask[g * pack + j]} << (width * j);
    q->ref_packed[g] = r;
  }
}

// The packed overlap words from ref_mask and tag_window (x < area).
template <int kPack>
EDFLOW_INLINE void pack_masks(int b, Masks* q) {
  pack_ref<kPack>(b, q);
  const int area = b + 2 * MatchPatch::kRadius;
  constexpr int pack = kPack, width = 64 / pack;
  for (int x = area; x < area + pack - 1; ++x)
    for (int l = 0; l < kOffsets; ++l) q->tag_window[x][l] = 0;
  for (int x = 0; x < area; ++x)
    for (int l = 0; l < kOffsets; ++l) {
      uint64_t t = 0;
      for (int j = 0; j < pack; ++j) t |= uint64_t{q->tag_window[x + j][l]} << (width * j);
      q->tag_packed[x][l] = t;
    }
}

// RB non-zero pixels per column group, the same for every x offset.
EDFLOW_INLINE void ref_counts(const RefMasks& q, const RowSummerConfig& cfg, RowSums* s) {
  const int last = last_group_start(cfg.block, cfg.npc);
  uint32_t before = 0, in_last = 0;
  for (int kx = 0; kx < cfg.block; ++kx)
    (kx >= last ? in_last : before) += static_cast<uint32_t>(std::popcount(q.ref_mask[kx]));
  s->ref_nz_before_last = before;
  s->ref_nz_last = in_last;
}

// The 7 totals of accumulators holding two 64-bit partial sums each (< 2^32).
EDFLOW_INLINE void reduce7(const __m128i a[kOffsets], uint32_t* out) {
  auto pack = [](__m128i lo, __m128i hi) { return _mm_or_si128(lo, _mm_slli_epi64(hi, 32)); };
  auto fold = [](__m128i s01, __m128i s23) {
    return _mm_add_epi32(_mm_unpacklo_epi64(s01, s23), _mm_unpackhi_epi64(s01, s23));
  };
  alignas(16) uint32_t t[8];
  _mm_store_si128(reinterpret_cast<__m128i*>(t), fold(pack(a[0], a[1]), pack(a[2], a[3])));
  _mm_store_si128(reinterpret_cast<__m128i*>(t + 4), fold(pack(a[4], a[5]), a[6]));
  for (int l = 0; l < kOffsets; ++l) out[l] = t[l];
}

// The kernels, each for every block size (b <= MatchPatch::kMaxBlock).
void sums_sse2(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]);
#if defined(EDFLOW_BLOCK_SUMS_AVX2)
bool cpu_has_avx2();
void sums_avx2(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]);
bool cpu_has_avx512();
void sums_avx512(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]);
// block_min's fused form (the minimum formed in registers, no sums stored).
void min_avx512(const MatchPatch& p, const RowSummerConfig& cfg, BlockMin* min);
#endif

}  // namespace edflow::ref::kernels
#endif  // __SSE2__
