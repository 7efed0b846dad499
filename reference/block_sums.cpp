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

const char* block_sum_kernel_name(BlockSumKernel k) {
  switch (k) {
    case BlockSumKernel::Portable: return "portable";
    case BlockSumKernel::Avx2: return "avx2";
    case BlockSumKernel::Avx512: return "avx512";
  }
  return "?";
}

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
bool block_min(const MatchPatch&, const RowSummerConfig&, BlockMin*) { return false; }

#else

namespace {

#define EDFLOW_INLINE inline __attribute__((always_inline))

constexpr int kRow = 64;  // bytes per prepared SA column (one cache line)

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

// RB non-zero pixels per column group, the same for every x offset.
EDFLOW_INLINE void ref_counts(const RefMasks& q, const RowSummerConfig& cfg, RowSums* s) {
  const int last = last_group_start(cfg.block, cfg.npc);
  uint32_t before = 0, in_last = 0;
  for (int kx = 0; kx < cfg.block; ++kx)
    (kx >= last ? in_last : before) += static_cast<uint32_t>(std::popcount(q.ref_mask[kx]));
  s->ref_nz_before_last = before;
  s->ref_nz_last = in_last;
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

// The patch as the AVX2 kernel reads it: RB as for SSE2, and SA as the TB
// windows of every column and y offset, masked to the block's lanes, as
// the AVX-512 kernel has them (Shifted): the inner loop is one vpsadbw
// with a memory operand and one vpaddq per column (pair) and offset, where
// the mask of each load was a third instruction (1225 of them per call at
// b = 25, against 217 window stores here).
template <int kLanes>
struct AvxPrepared : Masks {
  alignas(32) uint8_t ref[MatchPatch::kMaxBlock + 1][MatchPatch::kRefStride];
  // win[l] + x kLanes: SA column x, lanes l .. l + kLanes - 1 (+ bias),
  // zero from lane b on; one zero column after SA (the partner of an odd
  // last column at kLanes = 16, masked off there).
  alignas(32) uint8_t win[kOffsets][(MatchPatch::kMaxArea + 1) * kLanes];
};

// The windows of AvxPrepared from the patch (its rows are 48 lanes, so a
// window at l <= 6 of 32 lanes lies inside them).
template <int kLanes, bool kSigned>
EDFLOW_AVX2 EDFLOW_INLINE void put_windows(const MatchPatch& p, int b, AvxPrepared<kLanes>* q) {
  const int area = b + 2 * MatchPatch::kRadius;
  if constexpr (kLanes == 32) {
    const __m256i lane = _mm256_setr_epi8(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19,
                                          20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31);
    const __m256i m = _mm256_cmpgt_epi8(_mm256_set1_epi8(static_cast<char>(b)), lane);
    const __m256i bias = _mm256_set1_epi8(static_cast<char>(0x80));
    for (int x = 0; x < area; ++x)
      for (int l = 0; l < kOffsets; ++l) {
        __m256i v = load256(p.tag[x] + l);
        if constexpr (kSigned) v = _mm256_xor_si256(v, bias);
        _mm256_store_si256(reinterpret_cast<__m256i*>(q->win[l] + x * kLanes), _mm256_and_si256(v, m));
      }
    for (int l = 0; l < kOffsets; ++l)
      _mm256_store_si256(reinterpret_cast<__m256i*>(q->win[l] + area * kLanes), _mm256_setzero_si256());
  } else {
    const __m128i lane = _mm_setr_epi8(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const __m128i m = _mm_cmpgt_epi8(_mm_set1_epi8(static_cast<char>(b)), lane);
    const __m128i bias = _mm_set1_epi8(static_cast<char>(0x80));
    for (int x = 0; x < area; ++x)
      for (int l = 0; l < kOffsets; ++l) {
        __m128i v = load(p.tag[x] + l);
        if constexpr (kSigned) v = _mm_xor_si128(v, bias);
        _mm_store_si128(reinterpret_cast<__m128i*>(q->win[l] + x * kLanes), _mm_and_si128(v, m));
      }
    for (int l = 0; l < kOffsets; ++l)
      _mm_store_si128(reinterpret_cast<__m128i*>(q->win[l] + area * kLanes), _mm_setzero_si128());
  }
}

// The 7 offsets' SADs of RB column (pair) r against the windows of SA
// column x (kLanes 16: x and x + 1, in one load), the latter masked by
// keep if given. RB is the first source, so that the window is vpsadbw's
// memory operand (the SAD is symmetric; the first source is a register).
template <int kLanes, bool kMasked = false>
EDFLOW_AVX2 EDFLOW_INLINE void add_sads(__m256i acc[kOffsets], __m256i r, const AvxPrepared<kLanes>& q, int x,
                                        __m256i keep = __m256i{}) {
  for (int l = 0; l < kOffsets; ++l) {
    __m256i w = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(q.win[l] + x * kLanes));
    if constexpr (kMasked) w = _mm256_and_si256(w, keep);
    acc[l] = _mm256_add_epi64(acc[l], _mm256_sad_epu8(r, w));
  }
}

// add_overlap for AVX2, the 7 offsets in two registers of four 64-bit
// words (offsets 0-3 and 3-6, so that no load passes the 7 words): the
// popcounts by nibble lookup (vpshufb), added per byte (at most 8 a group,
// 16 groups: no byte overflows) and summed per word once per x offset
// (ov_total). The 7 scalar popcounts per group, with their loads and adds,
// were as many instructions as the SADs.
struct OverlapBytes {
  __m256i lo, hi;  // the kernel zeroes them (in its instruction set)
};
EDFLOW_AVX2 EDFLOW_INLINE __m256i popcount_bytes(__m256i v) {
  const __m256i lut = _mm256_setr_epi8(0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4, 0, 1, 1, 2, 1, 2, 2, 3, 1, 2,
                                       2, 3, 2, 3, 3, 4);
  const __m256i nibble = _mm256_set1_epi8(0x0f);
  return _mm256_add_epi8(_mm256_shuffle_epi8(lut, _mm256_and_si256(v, nibble)),
                         _mm256_shuffle_epi8(lut, _mm256_and_si256(_mm256_srli_epi16(v, 4), nibble)));
}
template <int kPack>
EDFLOW_AVX2 EDFLOW_INLINE void add_overlap_avx2(const Masks& q, int g, int i, OverlapBytes* ov) {
  const __m256i r = _mm256_set1_epi64x(static_cast<long long>(q.ref_packed[g]));
  const uint64_t* t = q.tag_packed[g * kPack + i];
  ov->lo = _mm256_add_epi8(ov->lo, popcount_bytes(_mm256_and_si256(r, load256(reinterpret_cast<const uint8_t*>(t)))));
  ov->hi = _mm256_add_epi8(ov->hi, popcount_bytes(_mm256_and_si256(r, load256(reinterpret_cast<const uint8_t*>(t + 3)))));
}
EDFLOW_AVX2 EDFLOW_INLINE void ov_total(const OverlapBytes& ov, uint32_t out[kOffsets]) {
  alignas(32) uint64_t lo[4], hi[4];
  _mm256_store_si256(reinterpret_cast<__m256i*>(lo), _mm256_sad_epu8(ov.lo, _mm256_setzero_si256()));
  _mm256_store_si256(reinterpret_cast<__m256i*>(hi), _mm256_sad_epu8(ov.hi, _mm256_setzero_si256()));
  for (int l = 0; l < kOffsets; ++l) out[l] = static_cast<uint32_t>(l < 4 ? lo[l] : hi[l - 3]);
}

// prepare's RB part for AVX2: a column's 32 lanes in one register (its
// non-zero bits by one compare), + bias, masked to b; then the zero
// column after the last. The SSE2 form took two of each.
template <int kLanes>
EDFLOW_AVX2 EDFLOW_INLINE void ref_avx2(const MatchPatch& p, int b, AvxPrepared<kLanes>* q) {
  const __m256i lane = _mm256_setr_epi8(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20,
                                        21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31);
  const __m256i m = _mm256_cmpgt_epi8(_mm256_set1_epi8(static_cast<char>(b)), lane);
  const __m256i bias = _mm256_set1_epi8(p.signed_counts ? static_cast<char>(0x80) : 0);
  const uint32_t block_bits = (1u << b) - 1;
  for (int kx = 0; kx < b; ++kx) {
    const __m256i v = _mm256_load_si256(reinterpret_cast<const __m256i*>(p.ref[kx]));
    q->ref_mask[kx] =
        ~static_cast<uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(v, _mm256_setzero_si256()))) & block_bits;
    _mm256_store_si256(reinterpret_cast<__m256i*>(q->ref[kx]), _mm256_and_si256(_mm256_xor_si256(v, bias), m));
  }
  _mm256_store_si256(reinterpret_cast<__m256i*>(q->ref[b]), _mm256_setzero_si256());
}

// prepare's SA masks for AVX2: the column's non-zero bits (48 lanes) from
// two compares, its 7 windows (bits l .. l + b - 1) by one variable shift
// of four 64-bit copies each, the low words gathered and stored at once:
// the eighth word lands on the next row's first, which the next column
// (or pack_masks past SA) overwrites. The scalar shifts and inserts were
// ~42 instructions a column.
template <int kPack>
EDFLOW_AVX2 EDFLOW_INLINE void tag_masks_avx2(const MatchPatch& p, int b, Masks* q) {
  const int area = b + 2 * MatchPatch::kRadius;
  const __m256i cut = _mm256_set1_epi64x(static_cast<long long>((uint64_t{1} << b) - 1));
  const __m256i shift_lo = _mm256_setr_epi64x(0, 1, 2, 3), shift_hi = _mm256_setr_epi64x(4, 5, 6, 7);
  const __m256i low_words = _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6);
  for (int x = 0; x < area; ++x) {
    const __m256i v = load256(p.tag[x]);
    const __m128i w = load(p.tag[x] + 32);
    const uint64_t nz =
        uint64_t{~static_cast<uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(v, _mm256_setzero_si256())))} |
        uint64_t{nonzero_bits(w)} << 32;
    const __m256i n = _mm256_set1_epi64x(static_cast<long long>(nz));
    const __m256i lo = _mm256_permutevar8x32_epi32(_mm256_and_si256(_mm256_srlv_epi64(n, shift_lo), cut), low_words);
    const __m256i hi = _mm256_permutevar8x32_epi32(_mm256_and_si256(_mm256_srlv_epi64(n, shift_hi), cut), low_words);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(q->tag_window[x]), _mm256_permute2x128_si256(lo, hi, 0x20));
  }
  pack_masks<kPack>(b, q);
}

// tag_counts for AVX2: the 7 windows of a column (and the next column's
// first, unused) popcounted in one register (nibble lookup, bytes summed
// per 32-bit word by two multiply-adds), the sliding sum over x offsets
// kept in a register and stored with lanes 0-6 masked. The scalar form
// was ~1000 instructions per call at b = 25.
EDFLOW_AVX2 EDFLOW_INLINE void tag_counts_avx2(const Masks& q, int b, RowSums sums[kOffsets]) {
  const int area = b + 2 * MatchPatch::kRadius;
  alignas(32) uint32_t n[MatchPatch::kMaxArea][8];
  const __m256i ones8 = _mm256_set1_epi8(1), ones16 = _mm256_set1_epi16(1);
  // Row x + 1 of tag_window follows row x (its first word is lane 7):
  // rows up to area are inside the array.
  static_assert(sizeof(Masks::tag_window) / sizeof(Masks::tag_window[0]) > MatchPatch::kMaxArea);
  for (int x = 0; x < area; ++x) {
    const __m256i bytes = popcount_bytes(load256(reinterpret_cast<const uint8_t*>(q.tag_window[x])));
    _mm256_store_si256(reinterpret_cast<__m256i*>(n[x]),
                       _mm256_madd_epi16(_mm256_maddubs_epi16(bytes, ones8), ones16));
  }
  const auto at = [&n](int x) { return reinterpret_cast<const __m256i*>(n[x]); };
  __m256i sum = _mm256_setzero_si256();
  for (int kx = 0; kx < b; ++kx) sum = _mm256_add_epi32(sum, _mm256_load_si256(at(kx)));
  const __m256i lanes = _mm256_setr_epi32(-1, -1, -1, -1, -1, -1, -1, 0);
  for (int i = 0; i < kOffsets; ++i) {
    _mm256_maskstore_epi32(reinterpret_cast<int*>(sums[i].tag_nz), lanes, sum);
    if (i + 1 < kOffsets)
      sum = _mm256_sub_epi32(_mm256_add_epi32(sum, _mm256_load_si256(at(b + i))), _mm256_load_si256(at(i)));
  }
}

// AVX2: one 32-lane vpsadbw per column and offset when b > 16; two columns
// (kx, kx + 1) of 16 lanes per vpsadbw when b <= 16 (adjacent windows, one
// load), the odd last column paired with the zero column after RB (and its
// partner's lanes masked off).
template <bool kWide>
EDFLOW_AVX2 void sums_avx2(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]) {
  constexpr int kLanes = kWide ? 32 : 16;
  const int b = cfg.block;
  AvxPrepared<kLanes> q;
  ref_avx2(p, b, &q);
  tag_masks_avx2<pack_for(kWide)>(p, b, &q);
  if (p.signed_counts)
    put_windows<kLanes, true>(p, b, &q);
  else
    put_windows<kLanes, false>(p, b, &q);
  // The low 16 lanes (the odd last column's; its partner's masked off).
  const __m256i m_lo = _mm256_inserti128_si256(_mm256_set1_epi8(static_cast<char>(0xff)), _mm_setzero_si128(), 1);
  ref_counts(q, cfg, &sums[0]);
  tag_counts_avx2(q, b, sums);
  for (int i = 0; i < kOffsets; ++i) {
    __m256i acc[kOffsets];
    for (auto& a : acc) a = _mm256_setzero_si256();
    // The overlaps in a loop of their own: inside the SAD loop their
    // registers (two sums, the lookup table, the nibble mask) beside the 7
    // accumulators made the compiler spill.
    OverlapBytes ov{_mm256_setzero_si256(), _mm256_setzero_si256()};
    constexpr int kPack = pack_for(kWide);
    for (int g = 0; g * kPack < b; ++g) add_overlap_avx2<kPack>(q, g, i, &ov);
    if (kWide) {
      // Two columns a step: one packed overlap word, half the loop control.
      for (int kx = 0; kx < b; kx += 2) {
        add_sads(acc, _mm256_load_si256(reinterpret_cast<const __m256i*>(q.ref[kx])), q, kx + i);
        if (kx + 1 < b) add_sads(acc, _mm256_load_si256(reinterpret_cast<const __m256i*>(q.ref[kx + 1])), q, kx + 1 + i);
      }
    } else {
      int kx = 0;
      for (; kx + 1 < b; kx += 2) add_sads(acc, load_pair(q.ref[kx], q.ref[kx + 1]), q, kx + i);
      if (kx < b) {  // the odd last column, with the zero column after RB
        add_sads<kLanes, true>(acc, load_pair(q.ref[kx], q.ref[kx + 1]), q, kx + i, m_lo);
      }
    }
    reduce7_avx2(acc, sums[i].sad);
    ov_total(ov, sums[i].overlap);
    sums[i].ref_nz_before_last = sums[0].ref_nz_before_last;
    sums[i].ref_nz_last = sums[0].ref_nz_last;
  }
}

bool cpu_has_avx512() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512vpopcntdq") &&
         __builtin_cpu_supports("avx512vbmi") && __builtin_cpu_supports("popcnt");
}

#define EDFLOW_AVX512 __attribute__((target("avx512f,avx512bw,avx512vl,avx512vpopcntdq,avx512vbmi,popcnt")))

// The lanes of y offsets 0-6 in a register of 8 64-bit counts or masks
// (zero-masking, also because GCC 12 warns on the unmasked shifts' undefined
// source operand).
constexpr __mmask8 kYLanes = (1u << kOffsets) - 1;

// The patch for the AVX-512 kernel: kLanes (>= b) lanes per column, the
// columns back to back, so one 64-byte load holds 64 / kLanes of them.
template <int kLanes>
struct Shifted : RefMasks {
  static constexpr int kCols = 64 / kLanes;
  static constexpr int kPack = pack_for(kLanes > 16);  // columns per overlap word
  // RB (+ bias) masked to lanes < b, zero columns from b to the end of the
  // last group of kCols.
  alignas(64) uint8_t ref[(MatchPatch::kMaxBlock + kCols) * kLanes];
  // win[l]: the TB window of y offset l of every SA column x (SA lanes
  // l .. l+b-1, + bias, lanes >= b zero) at x kLanes, so the inner loop needs
  // no shift, mask or insert. 32 spare bytes: the columns are written in
  // pairs (kLanes 32, 16) or eights (kLanes 8), zero past SA's last column.
  alignas(64) uint8_t win[kOffsets][(MatchPatch::kMaxArea * kLanes + 32 + 63) / 64 * 64];  // rows 64-byte aligned
  // Masks::tag_packed with the 7 y offsets in the lanes of one register
  // (lane 7 zero), counted with vpopcntq.
  alignas(64) uint64_t tag_packed[MatchPatch::kMaxArea][8];
  // tag_counts' sums per y offset: x offset 0's (TB non-zero pixels of SA
  // columns 0 .. b-1), and what each slide by one column adds (column
  // b + i less column i), formed as the windows' bits are: the 7 window
  // masks of every SA column were stored and read once more for this.
  alignas(64) uint64_t tag_first[8];
  alignas(64) uint64_t tag_slide[2 * MatchPatch::kRadius][8];
};

// The lanes < b of from (+ bias if kSigned, zero past b) at to, 32 bytes;
// returns their non-zero bits.
template <bool kSigned>
EDFLOW_AVX512 EDFLOW_INLINE uint32_t put_column(const uint8_t* from, __mmask32 in_block, __m256i bias, uint8_t* to) {
  const __m256i v = _mm256_maskz_loadu_epi8(in_block, from);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(to), kSigned ? _mm256_xor_si256(v, bias) : v);
  return _cvtmask32_u32(_mm256_test_epi8_mask(v, v));
}

// vpermt2b's indices for two SA columns' windows of y offset l side by
// side (V: 64 lanes, 32 a column, or 32 lanes, 16 a column): lane j of the
// pair is lane l + j of the first column, or lane l + j - n / 2 of the
// second (the second source's lanes are indices n on).
template <class V>
EDFLOW_AVX512 EDFLOW_INLINE V pair_index(int l) {
  constexpr int n = sizeof(V), half = n / 2;
  alignas(64) uint8_t index[n];
  for (int j = 0; j < n; ++j) index[j] = static_cast<uint8_t>(l + (j < half ? j : n + j - half));
  V v;
  __builtin_memcpy(&v, index, n);
  return v;
}

// The first 16 lanes of SA columns x .. x + 3 in one register.
EDFLOW_AVX512 EDFLOW_INLINE __m512i quad(const MatchPatch& p, int x) {
  const auto lanes = [&p, x](int c) { return _mm_load_si128(reinterpret_cast<const __m128i*>(p.tag[x + c])); };
  const __m256i lo = _mm256_inserti128_si256(_mm256_castsi128_si256(lanes(0)), lanes(1), 1);
  const __m256i hi = _mm256_inserti128_si256(_mm256_castsi128_si256(lanes(2)), lanes(3), 1);
  return _mm512_maskz_inserti64x4(0xff, _mm512_castsi256_si512(lo), hi, 1);  // zero-masking: see kYLanes
}
// The first 32 lanes of SA columns x, x + 1 in one register.
EDFLOW_AVX512 EDFLOW_INLINE __m512i pair32(const MatchPatch& p, int x) {
  const __m256i lo = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p.tag[x]));
  const __m256i hi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p.tag[x + 1]));
  return _mm512_maskz_inserti64x4(0xff, _mm512_castsi256_si512(lo), hi, 1);  // zero-masking: see kYLanes
}
// vpermt2b's indices for four columns' windows of y offset l from two
// pair32 registers: lane 16 c + k is lane l + k of column c, at 32 c in
// the two sources.
EDFLOW_AVX512 EDFLOW_INLINE __m512i quad_index(int l) {
  alignas(64) uint8_t index[64];
  for (int j = 0; j < 64; ++j) index[j] = static_cast<uint8_t>((j / 16) * 32 + l + j % 16);
  return _mm512_load_si512(index);
}
// vpermt2b's indices for eight columns' windows of y offset l from two
// quad registers: lane 8 c + k is lane l + k of column c, in source c / 4.
EDFLOW_AVX512 EDFLOW_INLINE __m512i octet_index(int l) {
  alignas(64) uint8_t index[64];
  for (int j = 0; j < 64; ++j) index[j] = static_cast<uint8_t>((j / 32) * 64 + (j / 8 % 4) * 16 + l + j % 8);
  return _mm512_load_si512(index);
}

// pack_ref in two instructions: at kPack 2 the packed words are ref_mask's
// dwords read as qwords (the masks past b zeroed); at 4, its dwords
// narrowed to words (b <= 16).
template <int kPack>
EDFLOW_AVX512 EDFLOW_INLINE void pack_ref_avx512(int b, RefMasks* q) {
  static_assert(MatchPatch::kMaxBlock < 32 && sizeof(q->ref_packed) >= 128);
  const auto in_block = static_cast<uint32_t>((uint64_t{1} << b) - 1);
  const __m512i lo = _mm512_maskz_loadu_epi32(static_cast<__mmask16>(in_block), q->ref_mask);
  const __m512i hi = _mm512_maskz_loadu_epi32(static_cast<__mmask16>(in_block >> 16), q->ref_mask + 16);
  if constexpr (kPack == 2) {
    _mm512_storeu_si512(q->ref_packed, lo);
    _mm512_storeu_si512(q->ref_packed + 8, hi);
  } else {
    static_assert(kPack == 4);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(q->ref_packed), _mm512_maskz_cvtepi32_epi16(0xffff, lo));
  }
}

// The sum of the 16 dwords of v (the zero-masking extracts: see kYLanes).
EDFLOW_AVX512 EDFLOW_INLINE uint32_t sum16(__m512i v) {
  const auto all = static_cast<__mmask8>(0xff);
  const __m256i s = _mm256_add_epi32(_mm512_maskz_extracti64x4_epi64(all, v, 0), _mm512_maskz_extracti64x4_epi64(all, v, 1));
  __m128i t = _mm_add_epi32(_mm256_castsi256_si128(s), _mm256_extracti128_si256(s, 1));
  t = _mm_add_epi32(t, _mm_shuffle_epi32(t, 0x4e));
  t = _mm_add_epi32(t, _mm_shuffle_epi32(t, 0xb1));
  return static_cast<uint32_t>(_mm_cvtsi128_si32(t));
}

// ref_counts by one vpopcntd per 16 columns, the last group's lanes summed
// apart.
EDFLOW_AVX512 EDFLOW_INLINE void ref_counts_avx512(const RefMasks& q, const RowSummerConfig& cfg, uint32_t* before,
                                                   uint32_t* in_last_group) {
  const auto in_block = static_cast<uint32_t>((uint64_t{1} << cfg.block) - 1);
  const uint32_t in_last = in_block & ~static_cast<uint32_t>((uint64_t{1} << last_group_start(cfg.block, cfg.npc)) - 1);
  const __m512i lo = _mm512_popcnt_epi32(_mm512_maskz_loadu_epi32(static_cast<__mmask16>(in_block), q.ref_mask));
  const __m512i hi =
      _mm512_popcnt_epi32(_mm512_maskz_loadu_epi32(static_cast<__mmask16>(in_block >> 16), q.ref_mask + 16));
  const __m512i all = _mm512_add_epi32(lo, hi);
  const __m512i last = _mm512_add_epi32(_mm512_maskz_mov_epi32(static_cast<__mmask16>(in_last), lo),
                                        _mm512_maskz_mov_epi32(static_cast<__mmask16>(in_last >> 16), hi));
  const uint32_t n_last = sum16(last);
  *before = sum16(all) - n_last;
  *in_last_group = n_last;
}

// One 32-lane masked load per RB column, written in ascending x, so the
// zero lanes a 32-byte store puts past a narrower column are overwritten
// by the next one; the SA windows 2 or 8 columns a store (vpermt2b). The
// TB windows' bits from one 64-lane load per SA column: lane l
// holds its non-zero bits >> l, cut to b; packed in descending x, each
// column's word the window's bits or the next column's word shifted by a
// field (the top field falls off the word), so no window is read twice.
template <int kLanes, bool kSigned>
EDFLOW_AVX512 EDFLOW_INLINE void prepare_shifted(const MatchPatch& p, int b, Shifted<kLanes>* q) {
  constexpr int kPack = Shifted<kLanes>::kPack, kWidth = 64 / kPack;
  const uint64_t block_bits = (uint64_t{1} << b) - 1;
  const __mmask32 in_block = _cvtu32_mask32(static_cast<uint32_t>(block_bits));
  const __m256i bias = _mm256_maskz_mov_epi8(in_block, _mm256_set1_epi8(static_cast<char>(0x80)));
  for (int kx = 0; kx < b; ++kx) q->ref_mask[kx] = put_column<kSigned>(p.ref[kx], in_block, bias, q->ref + kx * kLanes);
  _mm512_storeu_si512(q->ref + b * kLanes, _mm512_setzero_si512());
  pack_ref_avx512<kPack>(b, q);
  const int area = b + 2 * MatchPatch::kRadius;
  const __mmask64 in_column = _cvtu64_mask64((uint64_t{1} << MatchPatch::kTagStride) - 1);
  if constexpr (kLanes == 32) {
    const uint64_t pair_bits = block_bits | block_bits << 32;
    const __m512i bias2 = _mm512_maskz_mov_epi8(_cvtu64_mask64(pair_bits), _mm512_set1_epi8(static_cast<char>(0x80)));
    for (int x = 0; x < area; x += 2) {
      const __m512i c0 = _mm512_maskz_loadu_epi8(in_column, p.tag[x]);
      const __m512i c1 = _mm512_maskz_loadu_epi8(x + 1 < area ? in_column : _cvtu64_mask64(0), p.tag[x + 1]);
      for (int l = 0; l < kOffsets; ++l) {
        __m512i v = _mm512_maskz_permutex2var_epi8(_cvtu64_mask64(pair_bits), c0, pair_index<__m512i>(l), c1);
        if constexpr (kSigned) v = _mm512_xor_si512(v, bias2);
        _mm512_store_si512(q->win[l] + x * kLanes, v);
      }
    }
  } else if constexpr (kLanes == 16) {
    // Four columns' windows a 64-byte store (lanes l + j < 6 + 16: a
    // column's first 32 lanes, two columns a source register), where a
    // 32-byte store of two took twice the stores. The columns from area on
    // (up to 3, inside SA's rows) are never read: an x offset's last group
    // is masked to the block's columns.
    const __mmask64 quad_bits = _cvtu64_mask64(0x0001000100010001ull * block_bits);
    const __m512i bias4 = _mm512_maskz_mov_epi8(quad_bits, _mm512_set1_epi8(static_cast<char>(0x80)));
    for (int x = 0; x < area; x += 4) {
      const __m512i s0 = pair32(p, x), s1 = pair32(p, x + 2);  // x + 3 < area + 3 <= 25
      for (int l = 0; l < kOffsets; ++l) {
        __m512i v = _mm512_maskz_permutex2var_epi8(quad_bits, s0, quad_index(l), s1);
        if constexpr (kSigned) v = _mm512_xor_si512(v, bias4);
        _mm512_store_si512(q->win[l] + x * kLanes, v);
      }
    }
  } else if constexpr (kLanes == 8) {
    // Eight columns' windows at once (lanes l + j < 6 + 8: a column's first
    // 16 lanes, four columns a source register), one 64-byte store per y
    // offset where there were 8 (columns from area on zero).
    const __m512i bias8 = _mm512_maskz_mov_epi8(_cvtu64_mask64(0x0101010101010101ull * block_bits),
                                                _mm512_set1_epi8(static_cast<char>(0x80)));
    for (int x = 0; x < area; x += 8) {
      // Columns x + c < area, lanes < b (b <= 8, area <= 14 < kMaxArea: the loads stay in SA).
      const uint64_t cols = (area - x >= 8 ? ~uint64_t{0} : (uint64_t{1} << 8 * (area - x)) - 1);
      const __mmask64 keep = _cvtu64_mask64(cols & 0x0101010101010101ull * block_bits);
      const __m512i s0 = quad(p, x), s1 = quad(p, x + 4);
      for (int l = 0; l < kOffsets; ++l) {
        __m512i v = _mm512_maskz_permutex2var_epi8(keep, s0, octet_index(l), s1);
        if constexpr (kSigned) v = _mm512_xor_si512(v, bias8);
        _mm512_storeu_si512(q->win[l] + x * kLanes, v);
      }
    }
  }
  const __m512i shift = _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 0);
  const __m512i cut = _mm512_set1_epi64(static_cast<long long>(block_bits));
  __m512i packed = _mm512_setzero_si512(), first = _mm512_setzero_si512();
  for (int x = area - 1; x >= 0; --x) {
    const __m512i col = _mm512_maskz_loadu_epi8(in_column, p.tag[x]);
    const __m512i nz = _mm512_set1_epi64(static_cast<long long>(_cvtmask64_u64(_mm512_test_epi8_mask(col, col))));
    const __m512i w = _mm512_and_si512(_mm512_maskz_srlv_epi64(kYLanes, nz, shift), cut);
    packed = _mm512_or_si512(w, _mm512_maskz_slli_epi64(kYLanes, packed, kWidth));
    _mm512_store_si512(q->tag_packed[x], packed);
    // Column x's counts: in x offset 0's sum (x < b), or added by slide
    // x - b; taken off by slide x (x < 2r; that slide's column b + x came
    // earlier in this descending loop).
    const __m512i n = _mm512_popcnt_epi64(w);
    if (x >= b)
      _mm512_store_si512(q->tag_slide[x - b], n);
    else
      first = _mm512_add_epi64(first, n);
    if (x < 2 * MatchPatch::kRadius)
      _mm512_store_si512(q->tag_slide[x], _mm512_sub_epi64(_mm512_load_si512(q->tag_slide[x]), n));
  }
  _mm512_store_si512(q->tag_first, first);
}

// The low 32 bits of lanes 0-6: one narrowing move and a masked store (the
// store through memory and 7 scalar copies were ~15 instructions, 3 times
// per x offset).
EDFLOW_AVX512 EDFLOW_INLINE void store7(__m512i v, uint32_t out[kOffsets]) {
  _mm256_mask_storeu_epi32(out, kYLanes, _mm512_maskz_cvtepi64_epi32(kYLanes, v));
}

// Offsets l, l + 1 in the low and high dwords of each 64-bit lane. (The
// zero-masking forms here and below, all lanes kept: see kYLanes.)
EDFLOW_AVX512 EDFLOW_INLINE __m512i pack_pair(__m512i lo, __m512i hi) {
  return _mm512_or_si512(lo, _mm512_maskz_slli_epi64(0xff, hi, 32));
}
// Per 128-bit lane: the dwords of 4 offsets summed over its 2 qwords.
EDFLOW_AVX512 EDFLOW_INLINE __m512i fold_pairs(__m512i s01, __m512i s23) {
  return _mm512_add_epi32(_mm512_maskz_unpacklo_epi64(0xff, s01, s23), _mm512_maskz_unpackhi_epi64(0xff, s01, s23));
}

// The 7 totals of accumulators of 8 64-bit partial sums each (< 2^32): a
// sum tree across the registers, 4 levels of shuffles and adds for all 7
// (the 128-bit extracts and reduce7 were ~40 instructions per x offset,
// as many as the SADs themselves at b = 7).
EDFLOW_AVX512 EDFLOW_INLINE __m256i reduce7_avx512(const __m512i a[kOffsets]) {
  const __m512i lo = fold_pairs(pack_pair(a[0], a[1]), pack_pair(a[2], a[3]));  // offsets 0-3
  const __m512i hi = fold_pairs(pack_pair(a[4], a[5]), a[6]);                    // offsets 4-6
  // 128-bit lanes: lo 0 + 1, lo 2 + 3, hi 0 + 1, hi 2 + 3.
  const __m512i x = _mm512_add_epi32(_mm512_maskz_shuffle_i64x2(0xff, lo, hi, _MM_SHUFFLE(2, 0, 2, 0)),
                                     _mm512_maskz_shuffle_i64x2(0xff, lo, hi, _MM_SHUFFLE(3, 1, 3, 1)));
  // Lane 0: offsets 0-3 summed; lane 2: offsets 4-6.
  const __m512i y = _mm512_add_epi32(x, _mm512_maskz_shuffle_i64x2(0xff, x, x, _MM_SHUFFLE(2, 3, 0, 1)));
  const __m512i t = _mm512_maskz_shuffle_i64x2(0xff, y, y, _MM_SHUFFLE(2, 0, 2, 0));
  return _mm512_maskz_extracti64x4_epi64(0xff, t, 0);  // dwords 0-6, lane 7 zero
}

// The 32-bit lanes 0-6 of qword lanes 0-6.
EDFLOW_AVX512 EDFLOW_INLINE __m256i narrow7(__m512i v) { return _mm512_maskz_cvtepi64_epi32(kYLanes, v); }

// block_min: min_key (scale_matcher.cpp) over the x offsets as the kernel
// forms them, the sums kept in registers: no RowSums stored and loaded
// again (21 masked stores a call, and loads spanning them).
struct MinState {
  __m256i best, xy, wrap, minv;
  __mmask8 rejected;  // lane l: RB too sparse at y offset l; lane 7: no offset
  uint32_t wraps;     // count_9bit_wraps (scale_matcher.cpp)
};
EDFLOW_AVX512 EDFLOW_INLINE MinState min_start(const RowSummerConfig& cfg, uint32_t sparse) {
  MinState m;
  m.best = _mm256_set1_epi32(-1);
  m.wraps = 0;
  m.xy = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  m.wrap = _mm256_set1_epi32(cfg.valid_count_9bit ? 511 : -1);
  m.minv = _mm256_set1_epi32(cfg.min_valid);
  m.rejected = static_cast<__mmask8>((sparse | 0x80u) & 0xffu);
  return m;
}
// One x offset: its 7 block SADs, TB and overlap counts (dword lanes).
EDFLOW_AVX512 EDFLOW_INLINE void min_step(MinState* m, __m256i sad, __m256i tnz, __m256i ov) {
  const __m256i nine = _mm256_set1_epi32(511);
  m->wraps += static_cast<uint32_t>(_mm_popcnt_u32(_mm256_mask_cmpgt_epu32_mask(kYLanes, tnz, nine) |
                                                   _mm256_mask_cmpgt_epu32_mask(kYLanes, ov, nine)));
  const __m256i valid = _mm256_min_epu32(_mm256_and_si256(tnz, m->wrap), _mm256_and_si256(ov, m->wrap));
  const __mmask8 bad = static_cast<__mmask8>(m->rejected | _mm256_cmplt_epu32_mask(valid, m->minv));
  const __m256i key = _mm256_or_si256(_mm256_slli_epi32(_mm256_and_si256(sad, _mm256_set1_epi32(0xffff)), 6), m->xy);
  const __m256i invalid = _mm256_or_si256(_mm256_set1_epi32(kInvalidSad << 6), m->xy);
  m->best = _mm256_min_epu32(m->best, _mm256_mask_mov_epi32(key, bad, invalid));
  m->xy = _mm256_add_epi32(m->xy, _mm256_set1_epi32(8));
}
EDFLOW_AVX512 EDFLOW_INLINE void min_finish(const MinState& m, BlockMin* out) {
  __m256i v = _mm256_mask_mov_epi32(_mm256_set1_epi32(-1), kYLanes, m.best);
  v = _mm256_min_epu32(v, _mm256_permute2x128_si256(v, v, 0x01));
  v = _mm256_min_epu32(v, _mm256_shuffle_epi32(v, 0x4e));
  v = _mm256_min_epu32(v, _mm256_shuffle_epi32(v, 0xb1));
  out->key = static_cast<uint32_t>(_mm256_cvtsi256_si32(v));
  out->wraps_9bit = m.wraps;
}

// tag_counts with the 7 y offsets in the lanes of one register, from
// Shifted::tag_first and tag_slide.
template <int kLanes>
EDFLOW_AVX512 EDFLOW_INLINE __m512i tag_sum_avx512(const Shifted<kLanes>& q) {
  return _mm512_load_si512(q.tag_first);
}
// The sums slid from x offset i to i + 1.
template <int kLanes>
EDFLOW_AVX512 EDFLOW_INLINE __m512i slide_tag_sum(const Shifted<kLanes>& q, int i, __m512i sum) {
  return _mm512_add_epi64(sum, _mm512_load_si512(q.tag_slide[i]));
}
template <int kLanes>
EDFLOW_AVX512 EDFLOW_INLINE void tag_counts_avx512(const Shifted<kLanes>& q, RowSums sums[kOffsets]) {
  __m512i sum = tag_sum_avx512(q);
  for (int i = 0; i < kOffsets; ++i) {
    store7(sum, sums[i].tag_nz);
    if (i + 1 < kOffsets) sum = slide_tag_sum(q, i, sum);
  }
}

// add_overlap for the 7 y offsets at once: one vpopcntq. With half as many
// SAD instructions as AVX2, the 7 scalar popcounts per group would be the
// bottleneck.
template <int kLanes>
EDFLOW_AVX512 EDFLOW_INLINE void add_overlap_avx512(const Shifted<kLanes>& q, int g, int i, __m512i* ov) {
  constexpr int kPack = Shifted<kLanes>::kPack;
  const __m512i t = _mm512_load_si512(q.tag_packed[g * kPack + i]);
  const __m512i r = _mm512_set1_epi64(static_cast<long long>(q.ref_packed[g]));
  *ov = _mm512_add_epi64(*ov, _mm512_popcnt_epi64(_mm512_and_si512(r, t)));
}

// Column group g of RB against SA columns g kCols + i ..: its overlap
// words (kPack divides kCols: unrolled, no loop of their own; the 32
// registers hold them beside the 7 accumulators) and 7 SADs; unmasked
// (kMasked false), the window is vpsadbw's memory operand.
template <int kLanes, bool kMasked>
EDFLOW_AVX512 EDFLOW_INLINE void add_group(const Shifted<kLanes>& q, int b, int g, int i, __mmask64 k,
                                           __m512i acc[kOffsets], __m512i* ov) {
  constexpr int kCols = Shifted<kLanes>::kCols, kPack = Shifted<kLanes>::kPack;
  static_assert(kCols % kPack == 0);
  for (int j = 0; j < kCols / kPack; ++j)
    if (j == 0 || g * kCols + j * kPack < b) add_overlap_avx512(q, g * (kCols / kPack) + j, i, ov);
  const __m512i r = _mm512_load_si512(q.ref + g * 64);
  const int at = (g * kCols + i) * kLanes;
  for (int l = 0; l < kOffsets; ++l) {
    __m512i v;
    if constexpr (kMasked)
      v = _mm512_maskz_loadu_epi8(k, q.win[l] + at);
    else
      v = _mm512_loadu_si512(q.win[l] + at);
    acc[l] = _mm512_add_epi64(acc[l], _mm512_sad_epu8(r, v));  // v second: the memory operand
  }
}

// The SADs and overlaps of x offsets i .. i + kN - 1: into sums, or
// (kFused) into the minimum m, with the TB counts tag_sum of x offset i.
template <int kLanes, int kN, bool kFused>
EDFLOW_AVX512 EDFLOW_INLINE void offsets_avx512(const Shifted<kLanes>& q, int b, int groups, int i, __mmask64 last,
                                                RowSums sums[kOffsets], MinState* m, __m512i* tag_sum) {
  __m512i acc[kN][kOffsets], ov[kN];
  for (int n = 0; n < kN; ++n) {
    for (auto& a : acc[n]) a = _mm512_setzero_si512();
    ov[n] = _mm512_setzero_si512();
  }
  const __mmask64 k_all = _cvtu64_mask64(~uint64_t{0});
  // The last (masked) group first: after the loop the accumulators are
  // reduced directly (the other order kept a copy of each, in case the
  // loop ran no step).
  for (int n = 0; n < kN; ++n) add_group<kLanes, true>(q, b, groups - 1, i + n, last, acc[n], &ov[n]);
  for (int g = 0; g + 1 < groups; ++g)
    for (int n = 0; n < kN; ++n) add_group<kLanes, false>(q, b, g, i + n, k_all, acc[n], &ov[n]);
  for (int n = 0; n < kN; ++n) {
    if constexpr (kFused) {
      min_step(m, reduce7_avx512(acc[n]), narrow7(*tag_sum), narrow7(ov[n]));
      if (i + n + 1 < kOffsets) *tag_sum = slide_tag_sum(q, i + n, *tag_sum);
    } else {
      _mm256_mask_storeu_epi32(sums[i + n].sad, kYLanes, reduce7_avx512(acc[n]));
      store7(ov[n], sums[i + n].overlap);
    }
  }
}

// AVX-512: one 64-lane vpsadbw per kCols = 64 / kLanes columns and y
// offset (kLanes 32 when b > 16, 16 when b > 8, else 8; vpsadbw sums each
// 8 lanes, so any of these splits keeps the columns apart). Column group g
// of RB against SA columns g kCols + i ..: an unaligned load from win; in
// the last group the search lanes of columns >= b are masked off at the
// load (RB is zero there), as the AVX2 kernel masks its odd last column.
// kFused: block_min's result into *min, not the sums (nullptr).
template <int kLanes, bool kFused>
EDFLOW_AVX512 void sums_avx512(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets],
                               BlockMin* min) {
  constexpr int kCols = Shifted<kLanes>::kCols;
  const int b = cfg.block;
  Shifted<kLanes> q;
  if (p.signed_counts)
    prepare_shifted<kLanes, true>(p, b, &q);
  else
    prepare_shifted<kLanes, false>(p, b, &q);
  const int groups = (b + kCols - 1) / kCols;
  const int last_bytes = (b - (groups - 1) * kCols) * kLanes;
  const __mmask64 last = _cvtu64_mask64(last_bytes == 64 ? ~uint64_t{0} : (uint64_t{1} << last_bytes) - 1);
  uint32_t before = 0, in_last = 0;
  ref_counts_avx512(q, cfg, &before, &in_last);
  MinState m{};
  __m512i tag_sum = _mm512_setzero_si512();
  if constexpr (kFused) {
    m = min_start(cfg, ref_sparse_offsets(cfg, before, in_last));
    tag_sum = tag_sum_avx512(q);
  } else {
    tag_counts_avx512(q, sums);
  }
  // Two x offsets a pass (the last alone): one RB load and one loop
  // control serve both; 14 accumulators, 2 overlap sums and RB fit the 32
  // registers.
  for (int i = 0; i < kOffsets; i += 2) {
    if (i + 1 < kOffsets)
      offsets_avx512<kLanes, 2, kFused>(q, b, groups, i, last, sums, &m, &tag_sum);
    else
      offsets_avx512<kLanes, 1, kFused>(q, b, groups, i, last, sums, &m, &tag_sum);
  }
  if constexpr (kFused) {
    min_finish(m, min);
    min->ref_nz_before_last = before;
    min->ref_nz_last = in_last;
  } else {
    for (int i = 0; i < kOffsets; ++i) {
      sums[i].ref_nz_before_last = before;
      sums[i].ref_nz_last = in_last;
    }
  }
}

BlockSumKernel g_kernel = cpu_has_avx512() ? BlockSumKernel::Avx512
                          : cpu_has_avx2() ? BlockSumKernel::Avx2
                                           : BlockSumKernel::Portable;
#else
BlockSumKernel g_kernel = BlockSumKernel::Portable;
#endif

}  // namespace

void block_sums(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]) {
  const bool wide = cfg.block > 16;
#if defined(EDFLOW_BLOCK_SUMS_AVX2)
  if (g_kernel == BlockSumKernel::Avx512) {
    if (wide) return sums_avx512<32, false>(p, cfg, sums, nullptr);
    return cfg.block > 8 ? sums_avx512<16, false>(p, cfg, sums, nullptr) : sums_avx512<8, false>(p, cfg, sums, nullptr);
  }
  if (g_kernel == BlockSumKernel::Avx2) return wide ? sums_avx2<true>(p, cfg, sums) : sums_avx2<false>(p, cfg, sums);
#endif
  wide ? sums_sse2<true>(p, cfg, sums) : sums_sse2<false>(p, cfg, sums);
}

bool block_min(const MatchPatch& p, const RowSummerConfig& cfg, BlockMin* min) {
#if defined(EDFLOW_BLOCK_SUMS_AVX2)
  if (g_kernel == BlockSumKernel::Avx512) {
    if (cfg.block > 16) sums_avx512<32, true>(p, cfg, nullptr, min);
    else if (cfg.block > 8) sums_avx512<16, true>(p, cfg, nullptr, min);
    else sums_avx512<8, true>(p, cfg, nullptr, min);
    return true;
  }
#endif
  (void)p, (void)cfg, (void)min;
  return false;
}

BlockSumKernel block_sum_kernel() { return g_kernel; }

bool set_block_sum_kernel(BlockSumKernel k) {
#if defined(EDFLOW_BLOCK_SUMS_AVX2)
  if (k == BlockSumKernel::Avx2 && !cpu_has_avx2()) return false;
  if (k == BlockSumKernel::Avx512 && !cpu_has_avx512()) return false;
#else
  if (k != BlockSumKernel::Portable) return false;
#endif
  g_kernel = k;
  return true;
}

#endif  // __SSE2__

}  // namespace edflow::ref
