#include "reference/col_sad.h"

#include <cstdlib>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define EDFLOW_COL_SAD_AVX2 1
#endif

namespace edflow::ref {

namespace {
constexpr int kLanes = MatchPatch::kRefStride;

// Sum of |a - b| over 32 byte lanes; written as the plain reduction the
// compiler maps onto byte SAD instructions (psadbw).
inline unsigned sad32(const uint8_t* __restrict a, const uint8_t* __restrict b) {
  unsigned s = 0;
  for (int j = 0; j < kLanes; ++j) s += static_cast<unsigned>(std::abs(int{a[j]} - int{b[j]}));
  return s;
}

inline unsigned sad32_signed(const uint8_t* __restrict a, const uint8_t* __restrict b) {
  unsigned s = 0;
  for (int j = 0; j < kLanes; ++j)
    s += static_cast<unsigned>(std::abs(int{static_cast<int8_t>(a[j])} - int{static_cast<int8_t>(b[j])}));
  return s;
}

// a, b hold 0/1 per lane.
inline unsigned overlap32(const uint8_t* __restrict a, const uint8_t* __restrict b) {
  unsigned s = 0;
  for (int j = 0; j < kLanes; ++j) s += static_cast<unsigned>(a[j] & b[j]);
  return s;
}
}  // namespace

void col_sad(const uint8_t* __restrict ref_col, const uint8_t* __restrict tag_col, int b,
             bool signed_counts, ColumnSads* out) {
  // Reference lanes past b are zero, so a 32-lane SAD adds exactly the
  // target pixels past the block; prefix sums along the search column
  // remove them and give the sliding non-zero counts.
  constexpr int kSearch = MatchPatch::kTagStride;
  uint16_t value_prefix[kSearch + 1];
  uint8_t nonzero_prefix[kSearch + 1];
  alignas(32) uint8_t tag_nz[kSearch];
  alignas(32) uint8_t ref_nz_lane[kLanes];
  for (int n = 0; n < kSearch; ++n) tag_nz[n] = tag_col[n] != 0;
  for (int j = 0; j < kLanes; ++j) ref_nz_lane[j] = ref_col[j] != 0;
  value_prefix[0] = 0;
  nonzero_prefix[0] = 0;
  for (int n = 0; n < kSearch; ++n) {
    int v = signed_counts ? std::abs(int{static_cast<int8_t>(tag_col[n])}) : int{tag_col[n]};
    value_prefix[n + 1] = static_cast<uint16_t>(value_prefix[n] + v);
    nonzero_prefix[n + 1] = static_cast<uint8_t>(nonzero_prefix[n] + tag_nz[n]);
  }
  unsigned ref_nz = 0;
  for (int j = 0; j < kLanes; ++j) ref_nz += ref_nz_lane[j];
  out->ref_nonzero = static_cast<uint8_t>(ref_nz);
  for (int l = 0; l < kOffsets; ++l) {
    const uint8_t* t = tag_col + l;
    unsigned tail = value_prefix[l + kLanes] - value_prefix[l + b];
    unsigned full = signed_counts ? sad32_signed(ref_col, t) : sad32(ref_col, t);
    out->sad[l] = static_cast<uint16_t>(full - tail);
    out->tag_nonzero[l] = static_cast<uint8_t>(nonzero_prefix[l + b] - nonzero_prefix[l]);
    // Past b the reference is zero, so the overlap needs no mask.
    out->overlap[l] = static_cast<uint8_t>(overlap32(ref_nz_lane, tag_nz + l));
  }
}

ColSadBatch::ColSadBatch(const MatchPatch& p, int b) : p_(p), b_(b), signed_(p.signed_counts) {
  const int area = b_ + 2 * MatchPatch::kRadius;
  for (int j = 0; j < kLanes; ++j) lane_mask_[j] = j < b_ ? 0xff : 0;
  // Signed counts: x ^ 0x80 maps int8 onto uint8 keeping |a - b|, so one
  // unsigned SAD serves both; masked lanes become 0x80 on both sides.
#if defined(__SSE2__)
  const uint8_t bias = signed_ ? 0x80 : 0;
#else
  const uint8_t bias = 0;  // the scalar fallback's col_sad reads int8 itself
#endif
  for (int x = 0; x < b_; ++x) {
    unsigned n = 0;
    for (int j = 0; j < kLanes; ++j) {
      const uint8_t v = static_cast<uint8_t>(p.ref[x][j] & lane_mask_[j]);
      ref_[x][j] = static_cast<uint8_t>(v ^ bias);
      ref_nz_[x][j] = v != 0;
      n += v != 0;
    }
    ref_nz_count_[x] = static_cast<uint8_t>(n);
  }
  for (int x = 0; x < area; ++x) {
    uint8_t* nz = tag_nz_[x];
    // The mask alone (vectorised by the compiler), then the window of b
    // lanes slid down by one lane per offset: b + 2 x 6 additions where a
    // prefix sum over all 48 lanes was serial.
    for (int j = 0; j < MatchPatch::kTagStride; ++j) nz[j] = p.tag[x][j] != 0;
    unsigned c = 0;
    for (int j = 0; j < b_; ++j) c += nz[j];
    tag_nz_count_[x][0] = static_cast<uint8_t>(c);
    for (int l = 1; l < kOffsets; ++l) {
      c = c - nz[l - 1] + nz[l - 1 + b_];
      tag_nz_count_[x][l] = static_cast<uint8_t>(c);
    }
  }
}

namespace {
#if defined(EDFLOW_COL_SAD_AVX2)
bool cpu_has_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}
ColSadBatch::Kernel g_kernel =
    cpu_has_avx2() ? ColSadBatch::Kernel::Avx2 : ColSadBatch::Kernel::Portable;

// The 32 lanes l .. l+31 of the search column in one register: one vpsadbw
// gives four 64-bit partial sums (of 8 lanes each) per offset where SSE2
// needs two psadbw and an add. Compiled for AVX2 only here, so the rest of
// the build keeps its baseline instruction set.
__attribute__((target("avx2"))) inline unsigned hsum_sad256(__m256i s) {
  const __m128i h = _mm_add_epi64(_mm256_castsi256_si128(s), _mm256_extracti128_si256(s, 1));
  return static_cast<unsigned>(_mm_cvtsi128_si32(h) + _mm_cvtsi128_si32(_mm_srli_si128(h, 8)));
}

__attribute__((target("avx2"))) void column_avx2(const uint8_t* t, const uint8_t* tn,
                                                 const uint8_t* lane_mask, const uint8_t* ref,
                                                 const uint8_t* ref_nz, const uint8_t* tag_nz_count,
                                                 bool signed_counts, ColumnSads* out) {
  const __m256i m = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(lane_mask));
  const __m256i bias = _mm256_set1_epi8(signed_counts ? static_cast<char>(0x80) : 0);
  const __m256i r = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ref));
  const __m256i n = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ref_nz));
  const __m256i zero = _mm256_setzero_si256();
  for (int l = 0; l < kOffsets; ++l) {
    // Lanes l .. l+31 of a 48-lane column: inside the array for l <= 6.
    __m256i tt = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(t + l));
    tt = _mm256_xor_si256(_mm256_and_si256(tt, m), bias);
    const __m256i z = _mm256_and_si256(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(tn + l)), n);
    // One horizontal sum for both: the SAD is at most 32 x 255 < 2^16, so
    // the overlap count shifted to bits 16+ cannot be reached by a carry.
    const __m256i both = _mm256_add_epi64(_mm256_sad_epu8(tt, r),
                                          _mm256_slli_epi64(_mm256_sad_epu8(z, zero), 16));
    const unsigned v = hsum_sad256(both);
    out->sad[l] = static_cast<uint16_t>(v & 0xffff);
    out->overlap[l] = static_cast<uint8_t>(v >> 16);
    out->tag_nonzero[l] = tag_nz_count[l];
  }
}
#else
ColSadBatch::Kernel g_kernel = ColSadBatch::Kernel::Portable;
#endif
}  // namespace

ColSadBatch::Kernel ColSadBatch::kernel() { return g_kernel; }

bool ColSadBatch::set_kernel(Kernel k) {
#if defined(EDFLOW_COL_SAD_AVX2)
  if (k == Kernel::Avx2 && !cpu_has_avx2()) return false;
#else
  if (k == Kernel::Avx2) return false;
#endif
  g_kernel = k;
  return true;
}

#if defined(__SSE2__)
namespace {
inline unsigned hsum_sad(__m128i s) {  // the two 64-bit psadbw sums
  return static_cast<unsigned>(_mm_cvtsi128_si32(s) + _mm_cvtsi128_si32(_mm_srli_si128(s, 8)));
}
}  // namespace

void ColSadBatch::column(int kx, int i, ColumnSads* out) const {
  const uint8_t* t = p_.tag[kx + i];
  const uint8_t* tn = tag_nz_[kx + i];
  out->ref_nonzero = ref_nz_count_[kx];
#if defined(EDFLOW_COL_SAD_AVX2)
  if (g_kernel == Kernel::Avx2) {
    column_avx2(t, tn, lane_mask_, ref_[kx], ref_nz_[kx], tag_nz_count_[kx + i], signed_, out);
    return;
  }
#endif
  const __m128i m0 = _mm_load_si128(reinterpret_cast<const __m128i*>(lane_mask_));
  const __m128i m1 = _mm_load_si128(reinterpret_cast<const __m128i*>(lane_mask_ + 16));
  const __m128i bias = _mm_set1_epi8(signed_ ? static_cast<char>(0x80) : 0);
  const __m128i r0 = _mm_load_si128(reinterpret_cast<const __m128i*>(ref_[kx]));
  const __m128i r1 = _mm_load_si128(reinterpret_cast<const __m128i*>(ref_[kx] + 16));
  const __m128i n0 = _mm_load_si128(reinterpret_cast<const __m128i*>(ref_nz_[kx]));
  const __m128i n1 = _mm_load_si128(reinterpret_cast<const __m128i*>(ref_nz_[kx] + 16));
  const __m128i zero = _mm_setzero_si128();
  for (int l = 0; l < kOffsets; ++l) {
    // Lanes l .. l+31 of a 48-lane column: inside the array for l <= 6.
    __m128i t0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t + l));
    __m128i t1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t + l + 16));
    t0 = _mm_xor_si128(_mm_and_si128(t0, m0), bias);
    t1 = _mm_xor_si128(_mm_and_si128(t1, m1), bias);
    const __m128i sad = _mm_add_epi64(_mm_sad_epu8(t0, r0), _mm_sad_epu8(t1, r1));
    const __m128i z0 = _mm_and_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(tn + l)), n0);
    const __m128i z1 = _mm_and_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(tn + l + 16)), n1);
    const __m128i ov = _mm_sad_epu8(_mm_add_epi8(z0, z1), zero);
    out->sad[l] = static_cast<uint16_t>(hsum_sad(sad));
    out->overlap[l] = static_cast<uint8_t>(hsum_sad(ov));
    out->tag_nonzero[l] = tag_nz_count_[kx + i][l];
  }
}
#else
void ColSadBatch::column(int kx, int i, ColumnSads* out) const {
  col_sad(ref_[kx], p_.tag[kx + i], b_, signed_, out);  // ref_ is unbiased without SSE2
}
#endif

}  // namespace edflow::ref
