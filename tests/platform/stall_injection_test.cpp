// Stall injection (sim/stall_injection.h, MatchLib's random-stall mode):
// ColSad of every scale stalled at random keeps the per-event outputs
// (--rows, --host-output) byte for byte and changes only the timing; the
// stalls are counted per PE, follow the seed, and a pattern stalls exactly
// the items it names; a pattern that matches no PE is an error naming it.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_tool.h"

using nlohmann::json;

namespace {

const std::string kDemo = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";
const std::string kColSads = "'stall.pes=top.edflow.abmof.s?.col_sad'";

using Outcome = edflow::test::RunOutputs;

// demo01's first 60 ms with the given --set options.
Outcome run(const std::string& sets) {
  return edflow::test::run_outputs("-i " + kDemo + " --to 60000 " + sets);
}

const Outcome& baseline() {
  static const Outcome b = run("");
  return b;
}

uint64_t stat(const json& report, const std::string& pe, const char* name) {
  const json& s = report["stats"][pe];
  return s.contains(name) ? s[name]["value"].get<uint64_t>() : 0;
}

}  // namespace

TEST(StallInjection, ColSadStallsChangeTimingNotOutputs) {
  const Outcome& b = baseline();
  const Outcome s = run("--set " + kColSads + " --set stall.cycles=100 --set stall.probability=0.5");
  ASSERT_EQ(b.code, 0) << b.text;
  ASSERT_EQ(s.code, 0) << s.text;
  ASSERT_GT(b.rows.size(), 1000u);
  EXPECT_TRUE(b.rows == s.rows) << "the per-event rows changed under stalls";
  EXPECT_TRUE(b.host == s.host) << "the host output changed under stalls";
  const json& lb = b.report["output"]["host"]["latency_us"];
  const json& ls = s.report["output"]["host"]["latency_us"];
  EXPECT_GT(ls["p99"].get<double>(), lb["p99"].get<double>() + 1) << "stalls of 1 us must show in the latency";
  EXPECT_GT(ls["max"].get<double>(), lb["max"].get<double>());
  for (int sc = 0; sc < 3; ++sc) {
    const std::string pe = "top.edflow.abmof.s" + std::to_string(sc) + ".col_sad";
    const uint64_t items = s.report["pes"][pe]["items_in"].get<uint64_t>();
    const uint64_t stalled = stat(s.report, pe, "injected_stalls");
    EXPECT_GT(stalled, items * 4 / 10) << pe;  // about half of them
    EXPECT_LT(stalled, items * 6 / 10) << pe;
    EXPECT_EQ(stat(s.report, pe, "injected_stall_cycles"), stalled * 100) << pe;
    EXPECT_EQ(stat(b.report, pe, "injected_stalls"), 0u) << pe;
  }
  EXPECT_EQ(stat(s.report, "top.edflow.abmof.s0.row_summer", "injected_stalls"), 0u) << "only the matched PEs";
  EXPECT_EQ(s.report["config"]["stall.pes"]["value"], "top.edflow.abmof.s?.col_sad");
}

TEST(StallInjection, SeededAndPatterned) {
  const std::string pe = "top.edflow.abmof.s1.col_sad";
  const std::string sets = "--set 'stall.pes=" + pe + "' --set stall.cycles=30";
  const Outcome a = run(sets + " --set stall.seed=7");
  const Outcome again = run(sets + " --set stall.seed=7");
  const Outcome other = run(sets + " --set stall.seed=8");
  ASSERT_EQ(a.code, 0) << a.text;
  EXPECT_EQ(stat(a.report, pe, "injected_stalls"), stat(again.report, pe, "injected_stalls"));
  EXPECT_EQ(a.report["output"]["host"], again.report["output"]["host"]) << "the same seed, the same timing";
  EXPECT_NE(stat(a.report, pe, "injected_stalls"), stat(other.report, pe, "injected_stalls"));
  // Items n with n mod 10 < 3 stall: 3 of every 10, from item 0.
  const Outcome p = run(sets + " --set stall.mode=pattern --set stall.every=10 --set stall.burst=3");
  ASSERT_EQ(p.code, 0) << p.text;
  const uint64_t items = p.report["pes"][pe]["items_in"].get<uint64_t>();
  EXPECT_EQ(stat(p.report, pe, "injected_stalls"), items / 10 * 3 + std::min<uint64_t>(items % 10, 3));
  EXPECT_TRUE(p.rows == baseline().rows);
}

TEST(StallInjection, APatternMatchingNoPeIsAnError) {
  const Outcome r = run("--set 'stall.pes=top.edflow.no_such_pe'");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.text.find("stall.pes"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("matches no PE"), std::string::npos) << r.text;
}
