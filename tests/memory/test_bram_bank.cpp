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
