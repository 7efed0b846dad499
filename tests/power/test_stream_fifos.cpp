// The stream FIFOs' mapping (power/stream_fifos.h): SRL up to 32 deep,
// distributed RAM up to 8192 bits, block RAM beyond by the Tables 4.1/4.2
// rule; the as-built depths cost nothing beyond the fitted terms, and a
// depth away from them moves the IP's estimate.
#include <gtest/gtest.h>

#include "power/stream_fifos.h"

#include <utility>

namespace edflow::power {
namespace {

TEST(StreamFifos, MappingFollowsDepthAndSize) {
  EXPECT_EQ(map_fifo(10, 64).kind, FifoKind::Srl);
  EXPECT_EQ(map_fifo(32, 64).kind, FifoKind::Srl);
  EXPECT_EQ(map_fifo(70, 64).kind, FifoKind::Lutram);  // 4480 bits
  EXPECT_EQ(map_fifo(128, 64).kind, FifoKind::Lutram); // 8192 bits
  const auto big = map_fifo(256, 64);
  EXPECT_EQ(big.kind, FifoKind::Bram18k);
  EXPECT_EQ(big.r.bram18k, 2);  // 256 deep -> 512x36 in simple dual port, 2 wide
  EXPECT_EQ(map_fifo(10, 64).r.lut, 64 + 2 * 4);     // 1 SRL per bit + pointers
  EXPECT_EQ(map_fifo(70, 64).r.lut, 2 * 22 * 4 + 2 * 7);  // RAM64M: ceil(70/64) x ceil(64/3) x 4
}

TEST(StreamFifos, TheAsBuiltDepthsAddNothingAndOthersMove) {
  DesignConfig c;
  for (bool abmof : {false, true}) {
    const Resources d = stream_fifo_delta(c, abmof);
    EXPECT_EQ(d.lut, 0);
    EXPECT_EQ(d.bram18k, 0);
  }
  c.abmof_input_depth = 35;  // "can I halve this FIFO?": fewer LUTRAM LUTs
  EXPECT_LT(stream_fifo_delta(c, false).lut, 0);
  c = DesignConfig{};
  c.abmof_event_depth = 512;  // 13 per-event streams of 512 x 32 bits: block RAM
  EXPECT_EQ(stream_fifo_delta(c, true).bram18k, 13);
  const auto t = estimate_resources(c, Calibration{});
  EXPECT_EQ(t.at("abmof").bram18k, 348 + 13);
}

// The USB FIFO (fifo_generator_0, 16384 x 16 bits in: 16 BRAM18K) has its
// own row, outside Table 6.5's total (and the AER row); its depth moves it
// ("can I halve it?": 8 fewer) and nothing else.
TEST(StreamFifos, TheUsbFifoHasItsOwnRowOutsideTheTotal) {
  DesignConfig c;
  for (auto [depth, bram] : {std::pair{16384, 16}, {8192, 8}, {32768, 32}, {13, 1}}) {
    c.usb_fifo_depth = depth;
    const auto t = estimate_resources(c, Calibration{});
    EXPECT_EQ(t.at("usb.fifo").bram18k, bram) << depth;
    EXPECT_EQ(t.at("aer").bram18k, 9) << depth;
    EXPECT_EQ(t.total().bram18k, 348 + 32 + 9) << depth;
  }
}

}  // namespace
}  // namespace edflow::power
