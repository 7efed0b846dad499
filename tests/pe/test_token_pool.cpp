// Tokens by handle (models/pe/token_pool.h): a recycled token or patch is
// indistinguishable from a fresh one, a handle owns its item alone, and the
// storage stays valid for handles that outlive their pool.
#include <cstring>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "models/pe/edflow_token.h"
#include "reference/multiscale_slices.h"

namespace edflow::pe {
namespace {

TEST(TokenPool, RecycledTokenIsAFreshOne) {
  TokenPool pool;
  const EdflowToken* first = nullptr;
  {
    TokenRef t = pool.make();
    first = t.get();
    t->e.index = 41;
    t->corner = true;
    t->stream_end = 7;
    t->result.word = 0x5a5;
    t->init[2] = {3, -2};
  }
  EXPECT_EQ(pool.live(), 0u);
  TokenRef u = pool.make();
  EXPECT_EQ(u.get(), first);  // the free list is last in, first out
  const EdflowToken fresh{};
  EXPECT_EQ(u->e.index, fresh.e.index);
  EXPECT_EQ(u->corner, fresh.corner);
  EXPECT_EQ(u->stream_end, fresh.stream_end);
  EXPECT_EQ(u->result.word, fresh.result.word);
  EXPECT_EQ(u->init[2].dx, 0);
  EXPECT_EQ(u->init[2].dy, 0);
}

TEST(TokenPool, HandlesOwnTheirItemAlone) {
  TokenPool pool;
  TokenRef a = pool.make();
  a->e.index = 1;
  TokenRef b = std::move(a);
  EXPECT_FALSE(a);
  EXPECT_EQ(b->e.index, 1u);
  EXPECT_EQ(pool.live(), 1u);
  TokenRef c = pool.make();
  EXPECT_NE(c.get(), b.get());
  c = std::move(b);  // c's own item goes back to the pool
  EXPECT_EQ(pool.live(), 1u);
  EXPECT_EQ(c->e.index, 1u);
  c.reset();
  EXPECT_EQ(pool.live(), 0u);
}

TEST(TokenPool, StorageGrowsOnlyWithTheItemsInFlight) {
  TokenPool pool;
  for (int round = 0; round < 100; ++round) {
    std::vector<TokenRef> in_flight;
    for (int i = 0; i < 40; ++i) in_flight.push_back(pool.make());
    EXPECT_EQ(pool.live(), 40u);
  }
  EXPECT_EQ(pool.live(), 0u);
  EXPECT_GE(pool.capacity(), 40u);
  EXPECT_LT(pool.capacity(), 80u);  // chunks double: 16 + 16 + 32
}

TEST(TokenPool, HandlesOutliveTheirPool) {
  // A handle destroyed after the pool (a FIFO or a SystemC thread's stack
  // torn down later) still reads its item and gives it back safely;
  // AddressSanitizer or valgrind would flag a use after free here.
  TokenRef survivor;
  {
    TokenPool pool;
    survivor = pool.make();
    survivor->e.index = 99;
    TokenRef gone = pool.make();
  }
  EXPECT_EQ(survivor->e.index, 99u);
  survivor.reset();
}

// RWSlices reads into a pooled patch: the same pixels as the reference's
// own read_patch, also after a patch of a larger block was in that slot.
TEST(PatchPool, PatchReadIntoARecycledPatchEqualsAFreshRead) {
  ref::MultiscaleSlices m;
  for (int x = 0; x < 200; ++x)
    for (int y = 0; y < 200; ++y)
      for (int k = 0; k < (x + 2 * y) % 5; ++k) m.accumulate(0, 1, x, y, (x + y) % 3 != 0, nullptr);
  PatchPool pool;
  {
    PatchRef big = pool.make();
    m.read_patch(0, 0, 1, 100, 100, ref::InitOffset{1, 2}, 25, nullptr, *big);
    std::memset(big->tag[0], 0xab, sizeof big->tag[0]);  // whatever a consumer left in it
  }
  PatchRef small = pool.make();
  m.read_patch(0, 0, 1, 90, 80, ref::InitOffset{-1, 0}, 7, nullptr, *small);
  const ref::MatchPatch fresh = m.read_patch(0, 0, 1, 90, 80, ref::InitOffset{-1, 0}, 7, nullptr);
  int nonzero = 0;
  for (const auto& col : fresh.tag)
    for (uint8_t px : col) nonzero += px != 0;
  ASSERT_GT(nonzero, 50);  // the patch has content to compare
  EXPECT_EQ(small->block, fresh.block);
  EXPECT_EQ(small->signed_counts, fresh.signed_counts);
  EXPECT_EQ(small->out_of_range, fresh.out_of_range);
  EXPECT_EQ(std::memcmp(small->ref, fresh.ref, sizeof fresh.ref), 0);
  EXPECT_EQ(std::memcmp(small->tag, fresh.tag, sizeof fresh.tag), 0);
  EXPECT_EQ(small->ref[0][7], 0);  // lanes past b are zero, as the SAD kernel needs
  EXPECT_EQ(small->tag[0][20], 0);
}

// reuse() hands a patch out as it came back (no 2.8 kB reset): read_patch
// into it still gives a fresh read's bytes, after a larger block's read.
TEST(PatchPool, ReusedPatchKeepsItsContentAndRefillsToAFreshRead) {
  ref::MultiscaleSlices m;
  for (int x = 0; x < 200; ++x)
    for (int y = 0; y < 200; ++y)
      for (int k = 0; k < (x + 3 * y) % 4; ++k) m.accumulate(1, 2, x, y, true, nullptr);
  PatchPool pool;
  const ref::MatchPatch* slot = nullptr;
  {
    PatchRef big = pool.reuse();
    m.read_patch(1, 2, 2, 120, 90, ref::InitOffset{2, -3}, 31, nullptr, *big);
    slot = big.get();
  }
  PatchRef again = pool.reuse();
  ASSERT_EQ(again.get(), slot);  // the same item, last in first out
  EXPECT_EQ(again->block, 31);   // as it was given back
  m.read_patch(1, 2, 2, 60, 70, ref::InitOffset{}, 9, nullptr, *again);
  const ref::MatchPatch fresh = m.read_patch(1, 2, 2, 60, 70, ref::InitOffset{}, 9, nullptr);
  EXPECT_EQ(again->block, fresh.block);
  EXPECT_EQ(again->out_of_range, fresh.out_of_range);
  EXPECT_EQ(std::memcmp(again->ref, fresh.ref, sizeof fresh.ref), 0);
  EXPECT_EQ(std::memcmp(again->tag, fresh.tag, sizeof fresh.tag), 0);
  EXPECT_EQ(again->ref[20][3], 0);  // a column of the old block, zeroed
}

}  // namespace
}  // namespace edflow::pe
