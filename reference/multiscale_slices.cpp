#include "reference/multiscale_slices.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

#include "reference/block_sums.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#endif

namespace edflow::ref {

MultiscaleSlices::MultiscaleSlices(SlicePolarity polarity, SliceGeometry geometry, int scales)
    : polarity_(polarity), geo_(geometry), scales_(scales) {
  require(scales >= 1 && scales <= kScales, "abmof.scales",
          "the slice memory has 1 to " + std::to_string(kScales) + " scales");
  // kReadPad bytes past the last slot: ColumnReader loads whole patch lanes
  // (up to kTagStride) from a column's first row and masks what lies past it.
  for (int s = 0; s < scales_; ++s)
    mem_[s].assign(static_cast<size_t>(kSlices) * static_cast<size_t>(geo_.width(s)) *
                           static_cast<size_t>(geo_.height(s)) +
                       kReadPad,
                   0);
}

void MultiscaleSlices::accumulate(int scale, uint8_t slot, uint32_t x, uint32_t y, bool on,
                                  FindingLog* log) {
  const uint32_t mask = geo_.address_mask();
  uint32_t col = (x & mask) >> scale, row = (y & mask) >> scale;
  if (col >= static_cast<uint32_t>(geo_.width(scale)) ||
      row >= static_cast<uint32_t>(geo_.height(scale))) {
    note(log, Quirk::AbmofWriteOutOfRange);
    return;
  }
  if ((slot & 3) == swept_[scale].slot) swept_[scale].words = 0;
  uint8_t& p = mem_[scale][index(scale, slot, static_cast<int>(col), static_cast<int>(row))];
  if (polarity_ == SlicePolarity::Ignore) {
    if (p < 15) ++p;
    return;
  }
  int v = static_cast<int8_t>(p);
  v = on ? (v < 7 ? v + 1 : 7) : (v > -8 ? v - 1 : -8);
  p = static_cast<uint8_t>(static_cast<int8_t>(v));
}

void MultiscaleSlices::prefetch_pixel(int scale, uint8_t slot, uint32_t x, uint32_t y) const {
  const uint32_t mask = geo_.address_mask();
  const uint32_t col = (x & mask) >> scale, row = (y & mask) >> scale;
  if (col < static_cast<uint32_t>(geo_.width(scale)) && row < static_cast<uint32_t>(geo_.height(scale)))
    __builtin_prefetch(&mem_[scale][index(scale, slot, static_cast<int>(col), static_cast<int>(row))], 1);
}

void MultiscaleSlices::clear_next_words(int scale, uint8_t slot, int n) {
  // One counter width for every scale (ap_uint<13> as built: the words of a
  // scale-0 slice), so the smaller scales are swept several times a period.
  // Counter value c clears word c % words(scale) of the slot in [x][word]
  // order, column (c / wpc) % width, rows 32 (c % wpc) ..: the words of
  // successive values are successive 32-byte runs of the slot here, so n
  // values clear a run that wraps at most at the end of the slot (the
  // period, words(0), is a multiple of words(scale)). Both are powers of
  // two (slice sides 2^k, slice_geometry.h): the modulos are masks.
  if (n <= 0) return;
  const auto words = static_cast<uint32_t>(geo_.words(scale));
  const auto period = static_cast<uint32_t>(geo_.words(0));
  Swept& swept = swept_[scale];
  if (swept.slot != (slot & 3)) swept = Swept{static_cast<uint8_t>(slot & 3), 0};
  if (swept.words < words) {
    uint8_t* base = &mem_[scale][index(scale, slot, 0, 0)];
    uint32_t w = clear_count_[scale] & (words - 1);
    for (int left = n; left > 0;) {
      const uint32_t run = std::min(static_cast<uint32_t>(left), words - w);
      std::memset(base + static_cast<size_t>(w) * 32, 0, static_cast<size_t>(run) * 32);
      left -= static_cast<int>(run);
      w = (w + run) & (words - 1);
    }
    // n successive counter values clear n successive words (mod words).
    swept.words = static_cast<uint32_t>(std::min<uint64_t>(words, uint64_t{swept.words} + static_cast<uint64_t>(n)));
  }
  clear_count_[scale] = static_cast<uint32_t>(
      (uint64_t{clear_count_[scale]} + static_cast<uint64_t>(n)) & (period - 1));
}

void MultiscaleSlices::clear_slot(int scale, uint8_t slot) {
  const size_t n = static_cast<size_t>(geo_.width(scale)) * static_cast<size_t>(geo_.height(scale));
  std::memset(&mem_[scale][index(scale, slot, 0, 0)], 0, n);
}

void MultiscaleSlices::clear_first_words(int scale, uint8_t slot, int64_t n) {
  // Word w of a slot is column w / words_per_column, rows 32 (w % wpc) ..:
  // the first n words are the slot's first 32 n bytes here.
  const int64_t words = geo_.words(scale);
  const int64_t k = std::clamp<int64_t>(n, 0, words);
  std::memset(&mem_[scale][index(scale, slot, 0, 0)], 0, static_cast<size_t>(k) * 32);
}

namespace {
// kKeep + kMaxLanes - n: n bytes 0xff, then zeros (the lanes of a patch
// column that hold pixels).
constexpr int kMaxLanes = MatchPatch::kTagStride;
constexpr auto kKeep = [] {
  std::array<uint8_t, 2 * kMaxLanes> k{};
  for (int i = 0; i < kMaxLanes; ++i) k[static_cast<size_t>(i)] = 0xff;
  return k;
}();

// read_run's copy with AVX2 when the CPU has it (one masking load and one
// store per 32 lanes, where SSE2 takes a load, an and and a store per 16):
// count columns of kLanes (32 or 48) lanes from src, a column every
// `stride` bytes, masked by keep, into dst's columns of kLanes.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define EDFLOW_SLICE_COPY_AVX2 1
// Whether to use it: as the block match does (block_sum_kernel(), which
// asked the CPU once; its AVX-512 kernel implies AVX2), so a test that sets
// the portable kernel runs the portable copy too.
bool use_avx2() { return block_sum_kernel() != BlockSumKernel::Portable; }

template <int kLanes>
__attribute__((target("avx2"))) void copy_columns_avx2(const uint8_t* src, size_t stride, int count,
                                                       uint8_t* dst, const uint8_t* keep) {
  static_assert(kLanes == 32 || kLanes == 48);
  const __m256i k0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(keep));
  [[maybe_unused]] const __m128i k1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(keep + (kLanes == 48 ? 32 : 0)));
  for (int c = 0; c < count; ++c, src += stride, dst += kLanes) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst),
                        _mm256_and_si256(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(src)), k0));
    if constexpr (kLanes == 48)
      _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + 32),
                       _mm_and_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(src + 32)), k1));
  }
}
#endif
}  // namespace

// Rows row0 .. row0 + n - 1 of every column of one slot at one scale, as
// read_patch copies them into kLanes-lane patch columns: what is the same
// for all of its columns worked out once.
template <int kLanes>
struct MultiscaleSlices::ColumnReader {
  const uint8_t* slot;  // column 0, row 0
  uint32_t width;
  int height, row0, n;
  bool rows_inside;  // every row inside the array (the usual case)
  alignas(16) uint8_t keep[kLanes];  // n bytes 0xff, then zeros

  ColumnReader(const MultiscaleSlices& m, int scale, uint8_t slot_index, int first_row, int rows)
      : slot(&m.mem_[scale][m.index(scale, slot_index, 0, 0)]),
        width(static_cast<uint32_t>(m.geo_.width(scale))),
        height(m.geo_.height(scale)), row0(first_row), n(rows),
        rows_inside(first_row >= 0 && first_row + rows <= height) {
    std::memcpy(keep, kKeep.data() + (kMaxLanes - rows), kLanes);
  }

  const uint8_t* column(uint32_t col) const { return slot + static_cast<size_t>(col) * static_cast<size_t>(height); }
  // Column col into the kLanes lanes of dst, zero past n; false if any
  // pixel was outside the array (those read 0).
  bool read(uint32_t col, uint8_t* __restrict dst) const {
    if (col < width && rows_inside) {
      // Whole-lane loads and stores (vectorised; the bytes loaded past the
      // rows, at most kLanes - n, are the next column or the padding after
      // the array, masked off).
      const uint8_t* __restrict src = column(col) + row0;
      for (int j = 0; j < kLanes; ++j) dst[j] = src[j] & keep[j];
      return true;
    }
    std::memset(dst, 0, kLanes);
    if (col >= width) return false;
    const int lo = std::max(row0, 0), hi = std::min(row0 + n, height);
    if (lo < hi) std::memcpy(dst + (lo - row0), column(col) + lo, static_cast<size_t>(hi - lo));
    return false;
  }
  // Columns first .. first + count - 1 into dst[0 ..], as read() would copy
  // them, when they and their rows all lie inside the array (the usual
  // case); false, and nothing copied, otherwise. One source pointer stepped
  // by a column: read()'s per-column range test and address arithmetic
  // were most of read_patch's instructions.
  bool read_run(uint32_t first, int count, uint8_t (*__restrict dst)[kLanes]) const {
    if (!rows_inside || first + static_cast<uint32_t>(count) > width) return false;
    const uint8_t* __restrict src = column(first) + row0;
#if defined(EDFLOW_SLICE_COPY_AVX2)
    if (use_avx2()) {
      copy_columns_avx2<kLanes>(src, static_cast<size_t>(height), count, dst[0], keep);
      return true;
    }
#endif
    for (int c = 0; c < count; ++c, src += height)
      for (int j = 0; j < kLanes; ++j) dst[c][j] = src[j] & keep[j];
    return true;
  }
};

void MultiscaleSlices::prefetch_block(int scale, uint8_t ref_slot, uint32_t x, uint32_t y,
                                      int block) const {
  // The columns of read_patch's RB loop; a column's rows span one or two lines.
  const int h = block / 2 + MatchPatch::kRadius;
  const uint32_t mask = geo_.address_mask();
  const int xs = static_cast<int>((x & mask) >> scale), ys = static_cast<int>((y & mask) >> scale);
  const ColumnReader<MatchPatch::kRefStride> rb(*this, scale, ref_slot, ys - block / 2, block);
  if (!rb.rows_inside) return;
  const uint32_t first = ref_column(scale, xs - h);
  if (ref_column(scale, xs - h + block - 1) == first + static_cast<uint32_t>(block - 1) &&
      first + static_cast<uint32_t>(block) <= rb.width) {  // successive columns, as read_run
    const uint8_t* p = rb.column(first) + rb.row0;
    // Columns are a multiple of 64 bytes apart (the heights are powers of
    // two of at least 128, slice_geometry.h), so all of them cross a cache
    // line where the first does: the second hint only then.
    if (rb.height % 64 == 0 && (reinterpret_cast<uintptr_t>(p) & 63) + static_cast<uintptr_t>(block) <= 64) {
      for (int kx = 0; kx < block; ++kx, p += rb.height) __builtin_prefetch(p);
      return;
    }
    for (int kx = 0; kx < block; ++kx, p += rb.height) {
      __builtin_prefetch(p);
      __builtin_prefetch(p + block - 1);
    }
    return;
  }
  for (int kx = 0; kx < block; ++kx) {
    const uint32_t col = ref_column(scale, xs - h + kx);
    if (col >= rb.width) continue;
    const uint8_t* p = rb.column(col) + rb.row0;
    __builtin_prefetch(p);
    __builtin_prefetch(p + block - 1);
  }
}

MatchPatch MultiscaleSlices::read_patch(int scale, uint8_t ref_slot, uint8_t tag_slot, uint32_t x,
                                        uint32_t y, InitOffset init, int block,
                                        FindingLog* log) const {
  MatchPatch p;
  read_patch(scale, ref_slot, tag_slot, x, y, init, block, log, p);
  return p;
}

void MultiscaleSlices::read_patch(int scale, uint8_t ref_slot, uint8_t tag_slot, uint32_t x,
                                  uint32_t y, InitOffset init, int block, FindingLog* log,
                                  MatchPatch& p) const {
  constexpr int r = MatchPatch::kRadius;
  const int area = block + 2 * r;
  // Every lane of the columns the block uses is written below; the columns
  // past them are zeroed only as far as the patch's last read reached.
  const int old_block = p.block, old_area = old_block > 0 ? old_block + 2 * r : 0;
  for (int kx = block; kx < old_block; ++kx) std::memset(p.ref[kx], 0, sizeof p.ref[kx]);
  for (int tx = area; tx < old_area; ++tx) std::memset(p.tag[tx], 0, sizeof p.tag[tx]);
  p.block = block;
  p.signed_counts = polarity_ == SlicePolarity::Signed;
  const int h = block / 2 + r;  // half width of the column the hardware reads
  const uint32_t mask = geo_.address_mask();
  const int xs = static_cast<int>((x & mask) >> scale), ys = static_cast<int>((y & mask) >> scale);
  bool ok = true;
  // Each block's columns are successive slice columns unless the address
  // wraps (at most once in a block): then the first and last are b - 1
  // apart, and read_run copies them all when they are inside.
  const ColumnReader<MatchPatch::kRefStride> rb(*this, scale, ref_slot, ys - block / 2, block);
  const uint32_t rb_first = ref_column(scale, xs - h);
  if (ref_column(scale, xs - h + block - 1) != rb_first + static_cast<uint32_t>(block - 1) ||
      !rb.read_run(rb_first, block, p.ref))
    for (int kx = 0; kx < block; ++kx) ok &= rb.read(ref_column(scale, xs - h + kx), p.ref[kx]);
  const int yw = static_cast<int>(static_cast<uint32_t>(ys + init.dy) & mask);
  const ColumnReader<MatchPatch::kTagStride> sa(*this, scale, tag_slot, yw - h, area);
  const auto sa_column = [&](int tx) { return static_cast<uint32_t>(xs - h + tx + init.dx) & mask; };
  if (sa_column(area - 1) != sa_column(0) + static_cast<uint32_t>(area - 1) ||
      !sa.read_run(sa_column(0), area, p.tag))
    for (int tx = 0; tx < area; ++tx) ok &= sa.read(sa_column(tx), p.tag[tx]);
  p.out_of_range = !ok;
  if (!ok) note(log, Quirk::AbmofSliceReadOutOfRange);
}

}  // namespace edflow::ref
