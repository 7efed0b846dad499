#include "reference/block_sums.h"

#include "reference/block_sums_kernels.h"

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
#if defined(EDFLOW_BLOCK_SUMS_AVX2)
BlockSumKernel g_kernel = kernels::cpu_has_avx512() ? BlockSumKernel::Avx512
                          : kernels::cpu_has_avx2() ? BlockSumKernel::Avx2
                                                    : BlockSumKernel::Portable;
#else
BlockSumKernel g_kernel = BlockSumKernel::Portable;
#endif
}  // namespace

void block_sums(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]) {
#if defined(EDFLOW_BLOCK_SUMS_AVX2)
  if (g_kernel == BlockSumKernel::Avx512) return kernels::sums_avx512(p, cfg, sums);
  if (g_kernel == BlockSumKernel::Avx2) return kernels::sums_avx2(p, cfg, sums);
#endif
  kernels::sums_sse2(p, cfg, sums);
}

bool block_min(const MatchPatch& p, const RowSummerConfig& cfg, BlockMin* min) {
#if defined(EDFLOW_BLOCK_SUMS_AVX2)
  if (g_kernel == BlockSumKernel::Avx512) {
    kernels::min_avx512(p, cfg, min);
    return true;
  }
#endif
  (void)p, (void)cfg, (void)min;
  return false;
}

BlockSumKernel block_sum_kernel() { return g_kernel; }

bool set_block_sum_kernel(BlockSumKernel k) {
#if defined(EDFLOW_BLOCK_SUMS_AVX2)
  if (k == BlockSumKernel::Avx2 && !kernels::cpu_has_avx2()) return false;
  if (k == BlockSumKernel::Avx512 && !kernels::cpu_has_avx512()) return false;
#else
  if (k != BlockSumKernel::Portable) return false;
#endif
  g_kernel = k;
  return true;
}

#endif  // __SSE2__

}  // namespace edflow::ref
