// ColSad and RowSummer's accumulation fused for one scale (§6.4.3 PEs 4-5;
// HLS colStreamToColSumScale* + the sums of accumulateStreamScale*): the
// RowSums of every x offset of a patch, computed in one pass instead of
// (2r+1) b ColumnSads stored and added again by RowSummer::add_column.
//
// Per x offset, the 7 y-offset SADs are accumulated in registers over the b
// columns (SSE2: one masked unaligned search-column load and one psadbw per
// column and offset; AVX2: one vpsadbw on a window of the column prepared
// once, masked to b; two columns per register when b <= 16) and reduced once; the non-zero and overlap counts come from
// per-column bitmasks and popcount:
// overlap(i, l) = sum over kx of popcount(RB[kx] & (SA[kx+i] >> l)).
// The patch is prepared once (masks, the int8 bias of signed counts).
//
// The AVX-512 kernel prepares each search column's 7 y-offset windows once
// (lanes l .. l+b-1, masked to b, at 32, 16 or 8 lanes per column for b >
// 16, > 8, else), so one 64-byte load and one vpsadbw serve 2, 4 or 8
// columns with no per-offset shift, mask or insert (the last group's
// columns past b masked at the load); two columns' windows are picked at
// once by vpermt2b (b > 8); the overlap and TB counts of the 7 y offsets
// are one vpopcntq each.
//
// Equal to b col_sad + RowSummer::add_column calls per x offset with every
// kernel (tests/reference/test_block_sums.cpp); lanes past the block need
// not be zero. The kernel is chosen once at run time: AVX-512 (F, BW, VL,
// VPOPCNTDQ, VBMI) when the CPU has it, else AVX2, else SSE2 (scalar
// col_sad without SSE2).
#pragma once
#include "reference/match_patch.h"
#include "reference/row_summer.h"

namespace edflow::ref {

// sums[i]: the x offset i (-3 + i) of the patch, for cfg.block (1 ..
// MatchPatch::kMaxBlock) and cfg.npc.
void block_sums(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]);

// The same sums the way the hardware forms them (col_sad per column pair,
// RowSummer::add_column), the definition the fast kernels are tested against.
void block_sums_simple(const MatchPatch& p, const RowSummerConfig& cfg, RowSums sums[kOffsets]);

// What ScaleMatcher::find_min takes from the sums (RowSummer's checks and
// FindStreamMin's minimum over the 49 offsets), formed by the kernel
// without storing them.
// (No initialisers: ScaleMatcher::match makes one per call, which the
// kernels without the fused form leave untouched.)
struct BlockMin {
  uint32_t key;  // smallest block SAD << 6 | x << 3 | y (kInvalidSad where rejected)
  uint32_t wraps_9bit;  // offsets (x, y) with a TB or overlap count > 511
  uint32_t ref_nz_before_last, ref_nz_last;  // as in RowSums
};
// The same as block_sums and min_key over its sums (scale_matcher.cpp),
// where the kernel in use has the fused form (AVX-512); false, and *min
// unchanged, otherwise.
bool block_min(const MatchPatch& p, const RowSummerConfig& cfg, BlockMin* min);

enum class BlockSumKernel { Portable, Avx2, Avx512 };  // Portable: SSE2, or scalar without it
BlockSumKernel block_sum_kernel();
const char* block_sum_kernel_name(BlockSumKernel k);  // "portable", "avx2", "avx512"
// Selects a kernel for every later call (tests compare both); false if the
// CPU lacks it.
bool set_block_sum_kernel(BlockSumKernel k);

}  // namespace edflow::ref
