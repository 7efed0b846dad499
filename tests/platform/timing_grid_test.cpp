// The PE timing follows the thesis's formulas as the parameters change
// (§6.4.4: ColSad and RowSummer iterate (2r+1) ceil(b/NPC) times,
// FindStreamMin 2r+1), and time scales with the clock. Measured from runs of
// the virtual camera (dense ABMOF, thesis variant: formulas without the
// HLS overheads, no event skipping, ideal sensor and USB side).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json run(const std::string& sets) {
  return edflow::test::run_edflow(
      "--variant thesis --generate random:rate_meps=40,events=1500 --set match.dense=true "
      "--set abmof.skip_when_half_full=false --set aer.row_cycles=1 --set aer.col_cycles=1 "
      "--set aer.sensor_backlog=100000 --set aer.dvs_fifo_depth=100000 "
      "--set usb.bandwidth_mbyte_s=100000 " + sets);
}

double work_cycles(const json& r, const std::string& pe) {
  const auto& s = r["stats"]["top.edflow." + pe];
  const double period = 1e6 / r["config"]["clock_mhz"]["value"].get<double>();
  return s["work_time"]["value"].get<double>() / period / s["items_in"]["value"].get<double>();
}

double us_per_event(const json& r) {
  return r["run"]["simulated_time_s"].get<double>() * 1e6 /
         r["stats"]["top.edflow.abmof.density_check_and_feedback"]["items_in"]["value"].get<double>();
}

}  // namespace

TEST(TimingGrid, ColSadAndRowSummerFollowBlockAndNpc) {
  for (int b : {21, 25})
    for (int npc : {1, 2, 3, 5}) {
      const json r = run(fmt::format("--set match.block[0]={} --set match.npc[0]={}", b, npc));
      ASSERT_FALSE(r.is_discarded());
      const double want = 7.0 * std::ceil(static_cast<double>(b) / npc);
      EXPECT_DOUBLE_EQ(work_cycles(r, "abmof.s0.col_sad"), want) << "b " << b << " npc " << npc;
      EXPECT_DOUBLE_EQ(work_cycles(r, "abmof.s0.row_summer"), want) << "b " << b << " npc " << npc;
      EXPECT_DOUBLE_EQ(work_cycles(r, "abmof.s0.find_stream_min"), 7.0);
      EXPECT_DOUBLE_EQ(work_cycles(r, "abmof.s0.rw_slices"), b + 6.0 + 6.0);  // b + 2r columns + overhead
    }
}

TEST(TimingGrid, TheSlowestPeSetsTheFlowRate) {
  // NPC 1 at the fine scale: 175 cycles per flow event; NPC 2: 91 (§6.4.4).
  const json slow = run("--set match.npc[0]=1"), fast = run("--set match.npc[0]=2");
  EXPECT_NEAR(us_per_event(slow), 1.75, 0.05);
  EXPECT_NEAR(us_per_event(fast), 0.91, 0.03);
  // The medium scale (13 x 7 = 91) becomes the bottleneck above NPC 2.
  const json npc5 = run("--set match.npc[0]=5");
  EXPECT_NEAR(us_per_event(npc5), 0.91, 0.03);
}

TEST(TimingGrid, TimeScalesWithTheClock) {
  const json a = run("--set match.npc[0]=2 --set clock_mhz=100");
  const json b = run("--set match.npc[0]=2 --set clock_mhz=200");
  EXPECT_DOUBLE_EQ(work_cycles(a, "abmof.s0.col_sad"), work_cycles(b, "abmof.s0.col_sad"));
  EXPECT_NEAR(us_per_event(a) / us_per_event(b), 2.0, 0.05);
}

// abmof.scales: each scale's PEs are stages of one pipeline (scale n-1
// works on event k+1 while scale 0 works on event k), so the flow rate is
// set by the slowest PE of the scales present, not by the sum of their
// costs (the sum is one event's latency). Each coarser scale is made slower
// than the finer one so every scale shows: NPC 5 at scale 0 (ColSad
// 7 ceil(25/5) = 35, RWSlices 25 + 2r + 6 = 37), b = 13 at scale 1 (ColSad
// and RowSummer 7 x 13 = 91), b = 15 at scale 2 (7 x 15 = 105).
TEST(TimingGrid, TheSlowestPeOfTheScalesPresentSetsTheFlowRate) {
  const std::string grid = "--set match.npc[0]=5 --set match.block[2]=15 ";
  const double bottleneck[] = {37, 91, 105};            // cycles per flow event, n = 1, 2, 3
  const double colsad[] = {7.0 * 5, 7.0 * 13, 7.0 * 15};  // per scale
  for (int n = 1; n <= 3; ++n) {
    SCOPED_TRACE(n);
    const json r = run(grid + fmt::format("--set abmof.scales={}", n));
    ASSERT_FALSE(r.is_discarded());
    EXPECT_NEAR(us_per_event(r) * 100, bottleneck[n - 1], 0.5);  // 100 MHz
    for (int s = 0; s < 3; ++s) {
      const std::string pe = fmt::format("abmof.s{}.col_sad", s);
      ASSERT_EQ(r["stats"].contains("top.edflow." + pe), s < n) << pe;
      if (s < n) {
        EXPECT_DOUBLE_EQ(work_cycles(r, pe), colsad[s]) << pe;
      }
    }
  }
}
