// The multiscale slice memory against the as-built figures (DESIGN.md: 256 /
// 60 / 32 BRAM18K; Table 6.5: ABMOF 348, SFAST 32), §6.4.1's 16 RAMs, the
// footnote's 283 kB, and the clear state machine's timing.
#include <gtest/gtest.h>

#include "models/memory/multiscale_slice_memory.h"
#include "models/memory/slice_clear.h"

using namespace edflow::memory;

TEST(SliceMemory, AsBuiltShapesAndBram18k) {
  const MultiscaleSliceMemory m;
  ASSERT_EQ(m.rams().size(), 4u);
  const std::vector<int64_t> s0{4, 512, 16}, s1{4, 256, 8}, s2{4, 128, 4};
  EXPECT_EQ(m.abmof_scale(0).array.spec().dims, s0);
  EXPECT_EQ(m.abmof_scale(1).array.spec().dims, s1);
  EXPECT_EQ(m.abmof_scale(2).array.spec().dims, s2);
  EXPECT_EQ(m.sfast_ram()->array.spec().dims, s2);
  EXPECT_EQ(m.abmof_scale(0).bram18k(), 256);
  EXPECT_EQ(m.abmof_scale(1).bram18k(), 60);
  EXPECT_EQ(m.abmof_scale(2).bram18k(), 32);
  EXPECT_EQ(m.abmof_bram18k(), 348);
  EXPECT_EQ(m.sfast_bram18k(), 32);
  EXPECT_EQ(m.ram_blocks(), 16);  // §6.4.1
  EXPECT_EQ(m.abmof_scale(0).primitives_per_access(), 64);
  EXPECT_EQ(m.abmof_scale(1).primitives_per_access(), 15);
  EXPECT_EQ(m.abmof_scale(2).primitives_per_access(), 8);
  // Footnote 4 of §6.6: "1.9 Mb = 283 kB" needed. 1.9 Mb is right
  // (1889160 bits); it is 236 kB, so the thesis's 283 kB is an arithmetic slip.
  EXPECT_NEAR(m.needed_bits() / 1e6, 1.9, 0.05);
  EXPECT_NEAR(m.needed_bits() / 8 / 1000, 236.1, 0.1);
  // §6.6: ABMOF+SFAST use 855 KB of BRAM (380 x 18 Kb).
  EXPECT_NEAR((m.abmof_bram18k() + m.sfast_bram18k()) * kBram18kBits / 8.0 / 1024, 855.0, 0.5);
}

TEST(SliceMemory, SimpleDualPortWouldHalveTheCoarseScale) {
  SliceMemoryConfig cfg;
  cfg.ports = PortMode::SimpleDual;  // 512x36 becomes available at depth 512
  const MultiscaleSliceMemory m(cfg);
  EXPECT_EQ(m.abmof_scale(2).bram18k(), 16);
  EXPECT_EQ(m.abmof_scale(0).bram18k(), 256);
}

TEST(SliceMemory, ResolutionScalesAndSlicesMoveBram) {
  SliceMemoryConfig cfg;
  cfg.sensor_width = 640;  // 1024 wide: scale 0 16384 x 128 -> 16Kx1 x 128 per slice
  cfg.sensor_height = 480;
  const MultiscaleSliceMemory vga(cfg);
  EXPECT_EQ(vga.abmof_scale(0).bram18k(), 4 * 128);
  EXPECT_EQ(vga.abmof_scale(1).bram18k(), 4 * 32);  // 4096 words -> 4Kx4 x 32
  cfg = {};
  cfg.scales = 2;
  EXPECT_EQ(MultiscaleSliceMemory(cfg).abmof_bram18k(), 316);
  cfg = {};
  cfg.slices = 3;  // jAER's three slices: one RAM per scale fewer
  EXPECT_EQ(MultiscaleSliceMemory(cfg).abmof_bram18k(), 348 / 4 * 3);
  EXPECT_EQ(MultiscaleSliceMemory(cfg).ram_blocks(), 12);
}

TEST(SliceClear, BackgroundClearTakes4096CyclesAtDualPort) {
  const MultiscaleSliceMemory m;
  // §6.4.1 "about 4086 cycles": 8192 scale-0 words, two per cycle.
  EXPECT_EQ(m.clear_cycles(), 4096);
  SliceMemoryConfig cfg;
  cfg.ports = PortMode::Single;
  EXPECT_EQ(MultiscaleSliceMemory(cfg).clear_cycles(), 8192);
}

TEST(SliceClear, EarlyRotationIsCountedOrStalls) {
  BackgroundClear count(8192, 2, false);
  EXPECT_EQ(count.rotate(100), 100u);      // first rotation: the spare was clean at reset
  EXPECT_EQ(count.rotate(100 + 5000), 5100u);  // clear done at 4196: fine
  EXPECT_EQ(count.rotate(5100 + 1000), 6100u);  // only 1000 cycles: 2000 of 8192 words cleared
  EXPECT_EQ(count.counts().rotations, 3u);
  EXPECT_EQ(count.counts().early_rotations, 1u);
  EXPECT_EQ(count.counts().dirty_words, 8192u - 2000u);

  BackgroundClear stall(8192, 2, true);
  stall.rotate(0);
  EXPECT_EQ(stall.rotate(1000), 4096u);  // waits for the clear
  EXPECT_EQ(stall.counts().stall_cycles, 3096u);
  EXPECT_EQ(stall.counts().early_rotations, 0u);
}
