#include "reference/block_sums.h"

#include <bit>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__SSE2__) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define EDFLOW_BLOCK_SUMS_AVX2 1
#endif

namespace edflow::ref {

void block_sums_simple(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]) {
  const int b = cfg.block;
  RowSummer rows(cfg);
  ColumnSads c;
  uint8_t ref_col[MatchPatch::kRefStride];  // col_sad wants the lanes past b zero
  for (int i = 0; i < kOffsets; ++i) {
    rows.reset();
    for (int kx = 0; kx < b; ++kx) {
      for (int j = 0; j < MatchPatch::kRefStride; ++j) ref_col[j] = j < b ? p.ref[kx][j] : 0;
      col_sad(ref_col, p.tag[kx + i], b, p.signed_counts, &c);
      rows.add_column(kx, c);
    }
    sums[i] = rows.sums();
  }
}

#if !defined(__SSE2__)

void block_sums(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]) {
  block_sums_simple(p, cfg, sums);
}
BlockSumKernel block_sum_kernel() { return BlockSumKernel::Portable; }
bool set_block_sum_kernel(BlockSumKernel k) { return k == BlockSumKernel::Portable; }

#else

namespace {

#define EDFLOW_INLINE inline __attribute__((always_inline))

constexpr int kRow = 64;  // bytes per prepared SA column (one cache line)

// The patch as the kernels read it, prepared once per scale and event.
struct Prepared {
  // RB masked to the b lanes of the block, plus a zero column after the
  // last (the partner of an odd last column when two share a register).
  alignas(32) uint8_t ref[MatchPatch::kMaxBlock + 1][MatchPatch::kRefStride];
  // SA (+ bias) on 64-byte rows: the 32-byte window loads at lanes l .. l+31
  // (l <= 6) never cross a cache line, where half of them do on the
  // patch's 48-byte rows.
  alignas(kRow) uint8_t tag[MatchPatch::kMaxArea][kRow];
  uint32_t ref_mask[MatchPatch::kMaxBlock];  // bit y: RB[kx][y] != 0, y < b
  // bit y: SA[x][y + l] != 0, y < b: the TB window of y offset l; zero for
  // the columns past SA the packing below reaches.
  uint32_t tag_window[MatchPatch::kMaxArea + 3][kOffsets];
  // The overlap masks of kPack(b) columns side by side in one word (the sum
  // of their popcounts is the popcount of the word): RB columns g kPack ..,
  // and the TB windows of SA columns x, x + 1, .. in the same fields.
  uint64_t ref_packed[MatchPatch::kMaxBlock];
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

// Signed counts: x ^ 0x80 maps int8 onto uint8 keeping |a - b|, so one
// unsigned byte SAD serves both; the lanes masked off are 0 on both sides.
// Inlined into each kernel, so it is compiled for the kernel's instruction set.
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
  const int pack = pack_for(b > 16), width = 64 / pack;
  for (int x = area; x < area + pack - 1; ++x)
    for (int l = 0; l < kOffsets; ++l) q->tag_window[x][l] = 0;
  for (int g = 0; g * pack < b; ++g) {
    uint64_t r = 0;
    for (int j = 0; j < pack && g * pack + j < b; ++j) r |= uint64_t{q->ref_mask[g * pack + j]} << (width * j);
    q->ref_packed[g] = r;
  }
  for (int x = 0; x < area; ++x)
    for (int l = 0; l < kOffsets; ++l) {
      uint64_t t = 0;
      for (int j = 0; j < pack; ++j) t |= uint64_t{q->tag_window[x + j][l]} << (width * j);
      q->tag_packed[x][l] = t;
    }
}

// RB non-zero pixels per column group, the same for every x offset.
EDFLOW_INLINE void ref_counts(const Prepared& q, const RowSummerConfig& cfg, RowSums* s) {
  const int last = last_group_start(cfg.block, cfg.npc);
  uint32_t before = 0, in_last = 0;
  for (int kx = 0; kx < cfg.block; ++kx)
    (kx >= last ? in_last : before) += static_cast<uint32_t>(std::popcount(q.ref_mask[kx]));
  s->ref_nz_before_last = before;
  s->ref_nz_last = in_last;
}

// TB non-zero pixels of window l of every search column, summed over the b
// columns of each x offset: a window of columns slid by one per x offset.
EDFLOW_INLINE void tag_counts(const Prepared& q, int b, RowSums sums[kOffsets]) {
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
EDFLOW_INLINE void add_overlap(const Prepared& q, int g, int i, uint32_t ov[kOffsets]) {
  const uint64_t r = q.ref_packed[g];
  const uint64_t* t = q.tag_packed[g * kPack + i];
  for (int l = 0; l < kOffsets; ++l) ov[l] += static_cast<uint32_t>(std::popcount(r & t[l]));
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

// SSE2: two 16-lane psadbw per column and offset when b > 16, else one.
template <bool kWide>
void sums_sse2(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]) {
  const int b = cfg.block;
  Prepared q;
  prepare(p, b, &q);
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

#if defined(EDFLOW_BLOCK_SUMS_AVX2)
bool cpu_has_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
}

#define EDFLOW_AVX2 __attribute__((target("avx2,popcnt")))

EDFLOW_AVX2 EDFLOW_INLINE __m256i load256(const uint8_t* a) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(a));
}
// 16 lanes of two columns in one register: lo in lanes 0-15, hi in 16-31.
EDFLOW_AVX2 EDFLOW_INLINE __m256i load_pair(const uint8_t* lo, const uint8_t* hi) {
  return _mm256_inserti128_si256(_mm256_castsi128_si256(load(lo)), load(hi), 1);
}

EDFLOW_AVX2 EDFLOW_INLINE void reduce7_avx2(const __m256i a[kOffsets], uint32_t* out) {
  __m128i h[kOffsets];
  for (int l = 0; l < kOffsets; ++l)
    h[l] = _mm_add_epi64(_mm256_castsi256_si128(a[l]), _mm256_extracti128_si256(a[l], 1));
  reduce7(h, out);
}

// AVX2: one 32-lane vpsadbw per column and offset when b > 16; two columns
// (kx, kx + 1) of 16 lanes per vpsadbw when b <= 16, the odd last column
// paired with the zero column after RB (and masked off in the search column).
template <bool kWide>
EDFLOW_AVX2 void sums_avx2(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]) {
  const int b = cfg.block;
  Prepared q;
  prepare(p, b, &q);
  const __m256i nb = _mm256_set1_epi8(static_cast<char>(b));
  const __m256i lane = kWide ? _mm256_setr_epi8(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18,
                                                19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31)
                             : _mm256_setr_epi8(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 0, 1, 2, 3,
                                                4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m256i m = _mm256_cmpgt_epi8(nb, lane);                               // lanes < b
  const __m256i m_lo = _mm256_inserti128_si256(m, _mm_setzero_si128(), 1);  // the odd last column
  ref_counts(q, cfg, &sums[0]);
  tag_counts(q, b, sums);
  for (int i = 0; i < kOffsets; ++i) {
    __m256i acc[kOffsets];
    for (auto& a : acc) a = _mm256_setzero_si256();
    uint32_t ov[kOffsets] = {};
    if (kWide) {
      for (int kx = 0; kx < b; ++kx) {
        if (kx % 2 == 0) add_overlap<2>(q, kx / 2, i, ov);
        const uint8_t* t = q.tag[kx + i];
        const __m256i r = _mm256_load_si256(reinterpret_cast<const __m256i*>(q.ref[kx]));
        for (int l = 0; l < kOffsets; ++l)
          acc[l] = _mm256_add_epi64(acc[l], _mm256_sad_epu8(_mm256_and_si256(load256(t + l), m), r));
      }
    } else {
      for (int kx = 0; kx < b; kx += 2) {
        const bool pair = kx + 1 < b;
        if (kx % 4 == 0) add_overlap<4>(q, kx / 4, i, ov);
        const __m256i mk = pair ? m : m_lo;
        const uint8_t* t0 = q.tag[kx + i];
        const uint8_t* t1 = q.tag[kx + i + (pair ? 1 : 0)];  // inside SA; masked off when alone
        const __m256i r = load_pair(q.ref[kx], q.ref[kx + 1]);
        for (int l = 0; l < kOffsets; ++l)
          acc[l] = _mm256_add_epi64(acc[l], _mm256_sad_epu8(_mm256_and_si256(load_pair(t0 + l, t1 + l), mk), r));
      }
    }
    reduce7_avx2(acc, sums[i].sad);
    for (int l = 0; l < kOffsets; ++l) sums[i].overlap[l] = ov[l];
    sums[i].ref_nz_before_last = sums[0].ref_nz_before_last;
    sums[i].ref_nz_last = sums[0].ref_nz_last;
  }
}

BlockSumKernel g_kernel = cpu_has_avx2() ? BlockSumKernel::Avx2 : BlockSumKernel::Portable;
#else
BlockSumKernel g_kernel = BlockSumKernel::Portable;
#endif

}  // namespace

void block_sums(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]) {
  const bool wide = cfg.block > 16;
#if defined(EDFLOW_BLOCK_SUMS_AVX2)
  if (g_kernel == BlockSumKernel::Avx2) return wide ? sums_avx2<true>(p, cfg, sums) : sums_avx2<false>(p, cfg, sums);
#endif
  wide ? sums_sse2<true>(p, cfg, sums) : sums_sse2<false>(p, cfg, sums);
}

BlockSumKernel block_sum_kernel() { return g_kernel; }

bool set_block_sum_kernel(BlockSumKernel k) {
#if defined(EDFLOW_BLOCK_SUMS_AVX2)
  if (k == BlockSumKernel::Avx2 && !cpu_has_avx2()) return false;
#else
  if (k == BlockSumKernel::Avx2) return false;
#endif
  g_kernel = k;
  return true;
}

#endif  // __SSE2__

}  // namespace edflow::ref
