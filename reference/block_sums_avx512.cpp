// The AVX-512 block-sum kernel (block_sums.h), chosen at run time where
// the CPU has AVX-512 F, BW, VL, VPOPCNTDQ and VBMI; the only one with
// block_min's fused form.
#include "reference/block_sums_kernels.h"

#if defined(EDFLOW_BLOCK_SUMS_AVX2)
namespace edflow::ref::kernels {
namespace {

bool has_avx512() {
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
EDFLOW_AVX512 void avx512_pass(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets],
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

}  // namespace

bool cpu_has_avx512() { return has_avx512(); }

void sums_avx512(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]) {
  if (cfg.block > 16) return avx512_pass<32, false>(p, cfg, sums, nullptr);
  cfg.block > 8 ? avx512_pass<16, false>(p, cfg, sums, nullptr) : avx512_pass<8, false>(p, cfg, sums, nullptr);
}

void min_avx512(const MatchPatch& p, const RowSummerConfig& cfg, BlockMin* min) {
  if (cfg.block > 16) return avx512_pass<32, true>(p, cfg, nullptr, min);
  cfg.block > 8 ? avx512_pass<16, true>(p, cfg, nullptr, min) : avx512_pass<8, true>(p, cfg, nullptr, min);
}

}  // namespace edflow::ref::kernels
#endif  // EDFLOW_BLOCK_SUMS_AVX2
