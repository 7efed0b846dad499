// Resources against Table 6.5 and how they move on a small grid of design
// parameters, by the amounts the formulas give.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "power/profile.h"
#include "power/resources.h"
#include "power/thesis_figures.h"

using namespace edflow::power;

namespace {

Calibration shipped_factors() { return load_profile(profile_path("xc7z100-1")).calibration; }

ResourceTable table(const DesignConfig& cfg) { return estimate_resources(cfg, shipped_factors()); }

}  // namespace

TEST(Resources, Table65) {
  const auto t = table(DesignConfig{});
  for (const auto& f : thesis::kTable65) {
    SCOPED_TRACE(f.module);
    const auto& r = t.at(f.module);
    EXPECT_NEAR(r.lut, f.lut, 0.001 * f.lut);
    EXPECT_NEAR(r.ff, f.ff, 0.001 * f.ff);
    EXPECT_EQ(r.dsp, f.dsp);
  }
  // BRAM18K from the memory mapping alone: exact for the IPs.
  EXPECT_EQ(t.at("sfast").bram18k, 32);
  EXPECT_EQ(t.at("abmof").bram18k, 348);
  // AER: the memories the public sources name map to 9 (DVS FIFO 2048 x 15:
  // 2; x, y 1024 x 16: 1 each; ts 1024 x 64: 4; pol 1024 x 8: 1); Table 6.5
  // has 10. The tenth is not in the public sources (finding, docs/power.md).
  EXPECT_EQ(t.at("aer").bram18k, 9);
  EXPECT_EQ(thesis::kTable65[0].bram18k - t.at("aer").bram18k, 1);
  // PE rows add up to their IP.
  Resources pes;
  for (const char* m : {"abmof.rw_slices", "abmof.col_sad", "abmof.row_summer",
                        "abmof.find_stream_min", "abmof.control"})
    pes += t.at(m);
  EXPECT_NEAR(pes.lut, t.at("abmof").lut, 1e-6);
  EXPECT_EQ(pes.dsp, t.at("abmof").dsp);
}

// The AER block's memories one by one, and how the DVS FIFO's (unpublished)
// depth would move the count: no power-of-two depth gives Table 6.5's 10.
TEST(Resources, AerMemoriesOneByOne) {
  DesignConfig c;
  const auto m = aer_memories(c);
  ASSERT_EQ(m.size(), 5u);
  const std::vector<std::pair<std::string, int64_t>> want{
      {"dvs_fifo", 2}, {"x_fifo", 1}, {"y_fifo", 1}, {"ts_fifo", 4}, {"pol_fifo", 1}};
  int64_t total = 0;
  for (size_t i = 0; i < m.size(); ++i) {
    EXPECT_EQ(m[i].name, want[i].first);
    EXPECT_EQ(m[i].bram18k, want[i].second) << m[i].name;
    total += m[i].bram18k;
  }
  EXPECT_EQ(total, table(c).at("aer").bram18k);
  for (int depth : {512, 1024, 2048, 4096, 8192}) {
    c.dvs_fifo_depth = depth;
    const int64_t dvs = aer_memories(c)[0].bram18k;
    EXPECT_NE(dvs + 7, 10) << depth;  // 1, 1, 2, 4, 8 (+ 7): never 10
  }
}

// DSP = sum over scales of NPC x (2r+1) x b, + 4 outside the SADs.
TEST(Resources, DspFollowsNpcBlockSizeRadiusAndScales) {
  const auto dsp = [](const DesignConfig& c) { return table(c).at("abmof").dsp; };
  DesignConfig c;
  EXPECT_EQ(dsp(c), 3 * 7 * 25 + 7 * 13 + 7 * 7 + 4);
  c.match.npc.set(0, 2);  // the thesis's NPC = 2 at the fine scale (II 91)
  EXPECT_EQ(dsp(c), 2 * 7 * 25 + 7 * 13 + 7 * 7 + 4);
  c = {};
  c.match.block.set(0, 21);
  EXPECT_EQ(dsp(c), 669 - 3 * 7 * 4);
  c = {};
  c.search_radius = 2;
  EXPECT_EQ(dsp(c), 3 * 5 * 25 + 5 * 13 + 5 * 7 + 4);
  c = {};
  c.memory.scales = 2;  // abmof.scales
  EXPECT_EQ(dsp(c), 669 - 49);
  c = {};
  c.sad_in_dsp = false;
  EXPECT_EQ(dsp(c), 4);
  EXPECT_GT(table(c).at("abmof.col_sad").lut, table(DesignConfig{}).at("abmof.col_sad").lut);
}

TEST(Resources, LutMovesByTheFormulaTerms) {
  const double f = shipped_factors().lut_abmof;
  DesignConfig c;
  const double base = table(c).at("abmof").lut;
  c.match.block.set(0, 21);  // scale 0: b 25 -> 21, c 31 -> 27
  // ColSad: 11 x P n db + P (2 dc + 2 n db); rwSlices: 2 dc x 4 x 16.
  const double d = 11 * 3 * 7 * -4 + 3 * (2 * -4 + 2 * 7 * -4) + 2 * -4 * 4 * 16;
  EXPECT_NEAR(table(c).at("abmof").lut - base, f * d, 1e-6);
}

TEST(Resources, BramFollowsResolutionScalesAndPorts) {
  DesignConfig c;
  c.memory.sensor_width = 640;
  c.memory.sensor_height = 480;  // 1024 x 512 slices
  // scale 0: 16384 x 128 -> 16Kx1 x 128 per slice; scale 1: 4096 -> 4Kx4 x 32;
  // scale 2: 1024 -> 1Kx18 x 8 (as at 512: the true-dual-port floor).
  EXPECT_EQ(table(c).at("abmof").bram18k, 4 * (128 + 32 + 8));
  EXPECT_EQ(table(c).at("sfast").bram18k, 32);
  c = {};
  c.memory.scales = 2;
  EXPECT_EQ(table(c).at("abmof").bram18k, 348 - 32);
  c = {};
  c.memory.ports = edflow::memory::PortMode::SimpleDual;
  EXPECT_EQ(table(c).at("abmof").bram18k, 348 - 16);
  EXPECT_EQ(table(c).at("sfast").bram18k, 16);
}

// abmof.scales = n keeps the scales 0 .. n-1: their slice RAMs (4 slices of
// 64, 15, 8 BRAM18K at scales 0, 1, 2: 256, 60, 32) and their ColSad's SAD
// DSPs (NPC x (2r+1) x b: 525, 91, 49); SFAST's own copy of scale 2 and the
// 4 DSPs outside the SADs stay.
TEST(Resources, ScalesRemoveTheirSliceRamsAndSadDsps) {
  const int64_t bram[] = {256, 60, 32}, dsp[] = {3 * 7 * 25, 7 * 13, 7 * 7};
  int64_t want_bram = 0, want_dsp = 4;
  for (int n = 1; n <= 3; ++n) {
    SCOPED_TRACE(n);
    want_bram += bram[n - 1];
    want_dsp += dsp[n - 1];
    DesignConfig c;
    c.memory.scales = n;
    const auto t = table(c);
    EXPECT_EQ(t.at("abmof").bram18k, want_bram);
    EXPECT_EQ(t.at("abmof.rw_slices").bram18k, want_bram);
    EXPECT_EQ(t.at("abmof").dsp, want_dsp);
    EXPECT_EQ(t.at("abmof.col_sad").dsp, want_dsp - 4);
    EXPECT_EQ(t.at("sfast").bram18k, 32);
  }
  EXPECT_EQ(want_bram, 348);  // Table 6.5
  EXPECT_EQ(want_dsp, 669);
}

// The parts without a public LUT/FF figure are listed with where we looked,
// not priced as 0 silently: the reorder stage (in ABMOF's Table 6.5 total)
// and EFAST (Table 4.3 is another build).
TEST(Resources, UnmodelledPartsAreListedWithTheirSources) {
  const auto all = edflow::power::unmodelled_json(true);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0]["part"], "abmof.reorder_stream");
  EXPECT_EQ(all[1]["part"], "efast");
  EXPECT_NE(all[1]["note"].get<std::string>().find("Table 4.3"), std::string::npos);
  EXPECT_EQ(edflow::power::unmodelled_json(false).size(), 1u);  // EFAST is not in the as-built design
}
