// Where the virtual camera loses events, and why (thesis §5.3.3, §5.3.5):
// the AER handshake costs 20 cycles per event on different rows (5 Meps)
// but 5 then 8 cycles per event on one row; a USB link slower than the
// event stream fills the USB FIFO, and the loss is counted where it happens.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using edflow::test::run_edflow;


uint64_t dropped(const json& r, const std::string& reason) {
  for (auto& d : r["drops"])
    if (d["reason"] == reason) return d["count"].get<uint64_t>();
  ADD_FAILURE() << "no drop counter " << reason;
  return 0;
}

}  // namespace

TEST(AerLimits, DifferentRowsAbove5MepsAreDroppedAtTheSensorInterface) {
  const json r = run_edflow("--generate rows:rate_meps=8,events=100000 --set edflow.enabled=false");
  ASSERT_FALSE(r.is_discarded());
  EXPECT_DOUBLE_EQ(r["pes"]["top.davis_controller.dvs_state_machine"]["ii_cycles"]["min"].get<double>(), 20.0);
  // 20 cycles per event at 100 MHz carry 5 Meps: of 8 Meps, about 3/8 are lost.
  const double lost = static_cast<double>(dropped(r, "aer_backlog_full")) / 100000;
  EXPECT_NEAR(lost, 3.0 / 8.0, 0.03);
  EXPECT_EQ(r["output"]["host"]["events"].get<uint64_t>() + dropped(r, "aer_backlog_full"), 100000u);
}

TEST(AerLimits, TheSameRateOnOneRowPassesWhole) {
  const json r = run_edflow("--generate row:rate_meps=8,events=100000 --set edflow.enabled=false");
  ASSERT_FALSE(r.is_discarded());
  EXPECT_EQ(dropped(r, "aer_backlog_full"), 0u);
  EXPECT_EQ(dropped(r, "dvs_fifo_full"), 0u);
  EXPECT_EQ(r["output"]["host"]["events"].get<uint64_t>(), 100000u);
  EXPECT_DOUBLE_EQ(r["pes"]["top.davis_controller.dvs_state_machine"]["ii_cycles"]["min"].get<double>(), 5.0);
}

TEST(UsbLimits, ASlowLinkBacksUpIntoTheDvsFifoWhereEventsAreDropped) {
  const json r = run_edflow("--generate random:rate_meps=2,events=100000 --set usb.bandwidth_mbyte_s=2");
  ASSERT_FALSE(r.is_discarded());
  // The USB FIFO sits at its programmable full level, the IPs' FIFOs fill,
  // and the DVS state machine skips what finds its FIFO full.
  EXPECT_GE(r["fifos"]["top.usb_fifo"]["occupancy"]["max"].get<int>(), 10001);
  EXPECT_GE(r["fifos"]["top.davis_controller.dvs_fifo"]["occupancy"]["max"].get<int>(), 2048 - 18);
  EXPECT_GT(dropped(r, "dvs_fifo_full"), 10000u);
  EXPECT_EQ(r["output"]["host"]["events"].get<uint64_t>() + dropped(r, "dvs_fifo_full"), 100000u);
}

TEST(UsbLimits, DroppingInsteadOfStallingLosesWordsAtThePacker) {
  const json r = run_edflow("--generate random:rate_meps=2,events=30000 --set usb.bandwidth_mbyte_s=2 "
                     "--set usb.drop_when_full=true");
  ASSERT_FALSE(r.is_discarded());
  EXPECT_EQ(r["fifos"]["top.usb_fifo"]["occupancy"]["max"].get<int>(), 16384);
  EXPECT_GT(dropped(r, "usb_fifo_full (words)"), 1000u);
  EXPECT_EQ(dropped(r, "dvs_fifo_full"), 0u);
}

TEST(UsbFindings, PacketsAboveTheUsb2BulkLimitAreAFinding) {
  // A link slower than the stream: the FIFO never empties, packets grow to 1024 bytes.
  const json r = run_edflow("--generate random:rate_meps=2,events=20000 --set usb.bandwidth_mbyte_s=8");
  ASSERT_FALSE(r.is_discarded());
  bool found = false;
  for (auto& f : r["findings"])
    if (f["code"] == "usb.packet_exceeds_usb2_bulk_max") found = true;
  EXPECT_TRUE(found) << r["findings"].dump();
  const json fixed = run_edflow("--generate random:rate_meps=2,events=20000 --set usb.bandwidth_mbyte_s=8 "
                         "--set usb.max_packet_bytes=512");
  ASSERT_FALSE(fixed.is_discarded());
  for (auto& f : fixed["findings"]) EXPECT_NE(f["code"], "usb.packet_exceeds_usb2_bulk_max");
}
