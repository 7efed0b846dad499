// The SSE2 block-sum kernel (block_sums.h): the portable x86-64 one.
#include "reference/block_sums_kernels.h"

#if defined(__SSE2__)
namespace edflow::ref::kernels {
namespace {

constexpr int kRow = 64;  // bytes per prepared SA column (one cache line)

// The patch as the SSE2 kernel reads it, prepared once per scale and event.
struct Prepared : Masks {
  // RB masked to the b lanes of the block, plus a zero column after the
  // last (the partner of an odd last column when two share a register).
  alignas(32) uint8_t ref[MatchPatch::kMaxBlock + 1][MatchPatch::kRefStride];
  // SA (+ bias) on 64-byte rows: the 32-byte window loads at lanes l .. l+31
  // (l <= 6) never cross a cache line, where half of them do on the
  // patch's 48-byte rows.
  alignas(kRow) uint8_t tag[MatchPatch::kMaxArea][kRow];
};

// Signed counts: x ^ 0x80 maps int8 onto uint8 keeping |a - b|, so one
// unsigned byte SAD serves both; the lanes masked off are 0 on both sides.
// Inlined into each kernel, so it is compiled for the kernel's instruction set.
// The SSE2 kernel's; the AVX2 kernel has its own (ref_avx2,
// tag_masks_avx2, put_windows).
template <int kPack>
EDFLOW_INLINE void prepare(const MatchPatch& p, int b, Prepared* q) {
  const bool sgn = p.signed_counts;
  const __m128i bias = _mm_set1_epi8(sgn ? static_cast<char>(0x80) : 0);
  const __m128i nb = _mm_set1_epi8(static_cast<char>(b));
  const __m128i m0 = _mm_cmpgt_epi8(nb, _mm_setr_epi8(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15));
  const __m128i m1 = _mm_cmpgt_epi8(nb, _mm_setr_epi8(16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28,
                                                      29, 30, 31));
  const uint32_t block_bits = (1u << b) - 1;
  for (int kx = 0; kx < b; ++kx) {
    const __m128i v0 = load(p.ref[kx]), v1 = load(p.ref[kx] + 16);
    q->ref_mask[kx] = (nonzero_bits(v0) | nonzero_bits(v1) << 16) & block_bits;
    store(q->ref[kx], _mm_and_si128(_mm_xor_si128(v0, bias), m0));
    store(q->ref[kx] + 16, _mm_and_si128(_mm_xor_si128(v1, bias), m1));
  }
  store(q->ref[b], _mm_setzero_si128());
  store(q->ref[b] + 16, _mm_setzero_si128());
  const int area = b + 2 * MatchPatch::kRadius;
  for (int x = 0; x < area; ++x) {
    const __m128i v0 = load(p.tag[x]), v1 = load(p.tag[x] + 16), v2 = load(p.tag[x] + 32);
    const uint64_t nz = nonzero_bits(v0) | uint64_t{nonzero_bits(v1)} << 16 | uint64_t{nonzero_bits(v2)} << 32;
    for (int l = 0; l < kOffsets; ++l) q->tag_window[x][l] = static_cast<uint32_t>(nz >> l) & block_bits;
    store(q->tag[x], _mm_xor_si128(v0, bias));
    store(q->tag[x] + 16, _mm_xor_si128(v1, bias));
    store(q->tag[x] + 32, _mm_xor_si128(v2, bias));
  }
  pack_masks<kPack>(b, q);
}

// TB non-zero pixels of window l of every search column, summed over the b
// columns of each x offset: a window of columns slid by one per x offset.
EDFLOW_INLINE void tag_counts(const Masks& q, int b, RowSums sums[kOffsets]) {
  uint8_t n[MatchPatch::kMaxArea][kOffsets];
  for (int x = 0; x < b + 2 * MatchPatch::kRadius; ++x)
    for (int l = 0; l < kOffsets; ++l) n[x][l] = static_cast<uint8_t>(std::popcount(q.tag_window[x][l]));
  uint32_t sum[kOffsets] = {};
  for (int kx = 0; kx < b; ++kx)
    for (int l = 0; l < kOffsets; ++l) sum[l] += n[kx][l];
  for (int i = 0; i < kOffsets; ++i) {
    for (int l = 0; l < kOffsets; ++l) {
      sums[i].tag_nz[l] = sum[l];
      if (i + 1 < kOffsets) sum[l] = sum[l] + n[b + i][l] - n[i][l];
    }
  }
}

// Pixels non-zero in both RB and TB, added per y offset for the kPack
// columns of group g at x offset i (RB's masks have no bits past b, so the
// windows need none). Called from the SAD loops, so the scalar popcounts
// run beside the vector SADs.
template <int kPack>
EDFLOW_INLINE void add_overlap(const Masks& q, int g, int i, uint32_t ov[kOffsets]) {
  const uint64_t r = q.ref_packed[g];
  const uint64_t* t = q.tag_packed[g * kPack + i];
  for (int l = 0; l < kOffsets; ++l) ov[l] += static_cast<uint32_t>(std::popcount(r & t[l]));
}

// SSE2: two 16-lane psadbw per column and offset when b > 16, else one.
template <bool kWide>
void sse2_pass(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]) {
  const int b = cfg.block;
  Prepared q;
  prepare<pack_for(kWide)>(p, b, &q);
  const __m128i nb = _mm_set1_epi8(static_cast<char>(b));
  const __m128i m0 = _mm_cmpgt_epi8(nb, _mm_setr_epi8(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15));
  const __m128i m1 = _mm_cmpgt_epi8(nb, _mm_setr_epi8(16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28,
                                                      29, 30, 31));
  ref_counts(q, cfg, &sums[0]);
  tag_counts(q, b, sums);
  for (int i = 0; i < kOffsets; ++i) {
    __m128i acc[kOffsets];
    for (auto& a : acc) a = _mm_setzero_si128();
    uint32_t ov[kOffsets] = {};
    for (int kx = 0; kx < b; ++kx) {
      constexpr int kPack = pack_for(kWide);
      if (kx % kPack == 0) add_overlap<kPack>(q, kx / kPack, i, ov);
      const uint8_t* t = q.tag[kx + i];
      const __m128i r0 = _mm_load_si128(reinterpret_cast<const __m128i*>(q.ref[kx]));
      const __m128i r1 = _mm_load_si128(reinterpret_cast<const __m128i*>(q.ref[kx] + 16));
      for (int l = 0; l < kOffsets; ++l) {
        __m128i s = _mm_sad_epu8(_mm_and_si128(load(t + l), m0), r0);
        if (kWide) s = _mm_add_epi64(s, _mm_sad_epu8(_mm_and_si128(load(t + l + 16), m1), r1));
        acc[l] = _mm_add_epi64(acc[l], s);
      }
    }
    reduce7(acc, sums[i].sad);
    for (int l = 0; l < kOffsets; ++l) sums[i].overlap[l] = ov[l];
    sums[i].ref_nz_before_last = sums[0].ref_nz_before_last;
    sums[i].ref_nz_last = sums[0].ref_nz_last;
  }
}

}  // namespace

void sums_sse2(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]) {
  cfg.block > 16 ? sse2_pass<true>(p, cfg, sums) : sse2_pass<false>(p, cfg, sums);
}

}  // namespace edflow::ref::kernels
#endif  // __SSE2__
