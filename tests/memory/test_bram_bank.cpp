// Per-cycle port accounting: a port serves one access a cycle.
#include <gtest/gtest.h>

#include "models/memory/bram_bank.h"

using namespace edflow::memory;

TEST(BramBank, SinglePortSerialisesAccessesInOneCycle) {
  BramBank b({"sp", 1024, 32, PortMode::Single});
  EXPECT_EQ(b.access(10, Access::Read, 1), 10u);
  EXPECT_EQ(b.access(10, Access::Read, 2), 11u);  // same port, same cycle: one cycle later
  EXPECT_EQ(b.access(10, Access::Write, 3), 12u);
  EXPECT_EQ(b.counts().conflicts, 2u);
  EXPECT_EQ(b.counts().wait_cycles, 3u);
}

TEST(BramBank, TrueDualPortTakesTwoAccessesPerCycle) {
  BramBank b({"tdp", 1024, 32, PortMode::TrueDual});
  EXPECT_EQ(b.access(5, Access::Read), 5u);
  EXPECT_EQ(b.access(5, Access::Write), 5u);
  EXPECT_EQ(b.access(5, Access::Read), 6u);
  EXPECT_EQ(b.counts().conflicts, 1u);
}

TEST(BramBank, SimpleDualPortHasOneReadAndOneWritePort) {
  BramBank b({"sdp", 512, 36, PortMode::SimpleDual});
  EXPECT_EQ(b.access(0, Access::Read), 0u);
  EXPECT_EQ(b.access(0, Access::Write), 0u);
  EXPECT_EQ(b.access(0, Access::Clear), 1u);  // a clear is a write: the write port is taken
  EXPECT_EQ(b.access(0, Access::Read), 1u);
}

TEST(BramBank, CountsPrimitiveActivations) {
  BramBank b({"s0", 8192, 128, PortMode::TrueDual});  // as-built scale 0 slice: 8Kx2 x 64
  EXPECT_EQ(b.bram18k(), 64);
  b.access(0, Access::Read);
  b.access(0, Access::Clear);
  b.access(1, Access::Clear);
  EXPECT_EQ(b.primitive_accesses(Access::Read), 64u);
  EXPECT_EQ(b.primitive_accesses(Access::Clear), 128u);
  EXPECT_EQ(b.primitive_accesses(Access::Write), 0u);
  EXPECT_THROW(b.access(2, Access::Read, 8192), std::out_of_range);
}

TEST(BramBank, AHoldTakesTheWritePortsUntilReleased) {
  // The background clear state machine (§6.4.1) writes zeros through both
  // ports of a true dual-port bank: every access waits for the hold's end.
  BramBank tdp({"tdp", 8192, 128, PortMode::TrueDual});
  tdp.hold(100, 4196, 2);
  EXPECT_EQ(tdp.access(99, Access::Read), 99u);
  EXPECT_EQ(tdp.access(100, Access::Read), 4196u);
  EXPECT_EQ(tdp.counts().wait_cycles, 4096u);
  EXPECT_EQ(tdp.release(1100), 2000u);  // cut short after 1000 cycles: 2000 words
  EXPECT_EQ(tdp.counts().clears, 2000u);
  EXPECT_EQ(tdp.access(1100, Access::Write), 1100u);

  // Simple dual port: the clear has the one write port; reads go on.
  BramBank sdp({"sdp", 512, 128, PortMode::SimpleDual});
  sdp.hold(0, 512, 1);
  EXPECT_EQ(sdp.access(10, Access::Read), 10u);
  EXPECT_EQ(sdp.access(10, Access::Write), 512u);
  EXPECT_EQ(sdp.release(10000), 512u);  // ran to its end
  EXPECT_THROW({ sdp.hold(0, 10, 1); sdp.hold(5, 10, 1); }, std::logic_error);
}

// The taken ports are kept in blocks of 64 cycles of a ring: a wait that
// crosses into the next block, a hold ending inside a block, and a cycle a
// whole ring later (the block reused) behave as cycle by cycle.
TEST(BramBank, PortsAcrossBlocksOfTheRing) {
  BramBank b({"sp", 1024, 32, PortMode::Single});
  EXPECT_EQ(b.access(63, Access::Read), 63u);
  EXPECT_EQ(b.access(63, Access::Read), 64u);  // waits into the next block
  EXPECT_EQ(b.access(64, Access::Write), 65u);
  EXPECT_EQ(b.access(62, Access::Read), 62u);  // earlier cycles of the block stay free
  EXPECT_EQ(b.access(63, Access::Read), 66u);
  EXPECT_EQ(b.counts().wait_cycles, 1u + 1u + 3u);
  // A ring later (16384 cycles): the block holds newer cycles, all free.
  EXPECT_EQ(b.access(63 + (1 << 14), Access::Read), 63u + (1 << 14));
  EXPECT_EQ(b.access(64 + (1 << 14), Access::Read), 64u + (1 << 14));
  EXPECT_EQ(b.access(63 + (1 << 14), Access::Read), 65u + (1 << 14));

  BramBank t({"tdp", 1024, 32, PortMode::TrueDual});
  t.hold(1000, 1090, 2);  // ends at cycle 1090, inside a block
  EXPECT_EQ(t.access(1000, Access::Read), 1090u);
  EXPECT_EQ(t.access(1000, Access::Read), 1090u);  // the second port
  EXPECT_EQ(t.access(1000, Access::Clear), 1091u);
  EXPECT_EQ(t.counts().conflicts, 3u);
  EXPECT_EQ(t.counts().wait_cycles, 90u + 90u + 91u);
}
