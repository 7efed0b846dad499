// The AVX2 block-sum kernel (block_sums.h), chosen at run time where the
// CPU has AVX2 and POPCNT.
#include "reference/block_sums_kernels.h"

#if defined(EDFLOW_BLOCK_SUMS_AVX2)
namespace edflow::ref::kernels {
namespace {

bool has_avx2() {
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
EDFLOW_AVX2 void avx2_pass(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]) {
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

}  // namespace

bool cpu_has_avx2() { return has_avx2(); }

void sums_avx2(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]) {
  cfg.block > 16 ? avx2_pass<true>(p, cfg, sums) : avx2_pass<false>(p, cfg, sums);
}

}  // namespace edflow::ref::kernels
#endif  // EDFLOW_BLOCK_SUMS_AVX2
