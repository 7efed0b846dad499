// What each PE can really do (issue 20): on demo01 the report gives every
// PE's service II (the cycles of its own cost formula per item, by kind of
// item) beside the achieved interval, names the PE that bounds the EDFLOW
// IP (the as-built reOrderStream of scale 1: (2r+1) ceil(13/1) + 9 = 100
// cycles per matched event, 1 per other) with its utilisation, the latency
// of streaming PEs to their last column, and when things first happened:
// a FIFO full, a drop at its place with its event.
#include <string>

#include <gtest/gtest.h>

#include "tests/support/run_tool.h"

using nlohmann::json;

namespace {

const std::string kDemo = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";
const std::string kSample = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";
const std::string kReorder1 = "top.edflow.abmof.s1.reorder_stream";

}  // namespace

TEST(Service, Demo01NamesReorderStreamScale1AsTheIpsBound) {
  const json r = edflow::test::run_edflow("--input " + kDemo);
  ASSERT_FALSE(r.is_discarded());
  const auto& b = r["bottleneck"]["by_module"]["top.edflow"];
  EXPECT_EQ(b["pe"], kReorder1);
  EXPECT_EQ(b["costliest_kind"]["kind"], "matched");
  EXPECT_DOUBLE_EQ(b["costliest_kind"]["mean_cycles"].get<double>(), 100.0);
  const auto& pe = r["pes"][kReorder1];
  const auto& s = pe["service_cycles"];
  EXPECT_EQ(s["source"], "cost_formula");
  EXPECT_EQ(s["count"], pe["items_in"]);
  EXPECT_DOUBLE_EQ(s["by_kind"]["other"]["max"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(s["by_kind"]["matched"]["min"].get<double>(), 100.0);
  // The achieved interval is the input's spacing, far above what it needs.
  EXPECT_GT(pe["ii_cycles"]["mean"].get<double>(), 100.0);
  EXPECT_LT(s["mean"].get<double>(), 30.0);
  // Utilisation: its work over the simulated time.
  const double work_s = s["work"].get<double>() * 10e-9;
  EXPECT_NEAR(b["utilisation"].get<double>(), work_s / r["run"]["simulated_time_s"].get<double>(), 1e-9);
  // A matched event's first column leaves after stream_lead (3) cycles, its
  // last after the 100 (the latency to the first is all the old report had).
  EXPECT_LE(pe["latency_cycles"]["p99"].get<double>(), 3.0);
  EXPECT_EQ(pe["latency_stream_end_cycles"]["count"],
            r["stats"]["top.edflow.abmof.dvs_interface"]["selected"]["value"]);  // matched ones, rotations too
  EXPECT_GE(pe["latency_stream_end_cycles"]["min"].get<double>(), 100.0);
  // ColSad at scale 1: 91 iterations + 4 (HLS 95) per matched event.
  EXPECT_DOUBLE_EQ(r["pes"]["top.edflow.abmof.s1.col_sad"]["service_cycles"]["by_kind"]["matched"]["mean"].get<double>(),
                   95.0);
  // The column streams are full at times (1-2 %); the offsets never.
  const auto& full = r["fifos"]["top.edflow.abmof.s1.columns"]["first_full"];
  ASSERT_TRUE(full.is_object()) << r["fifos"]["top.edflow.abmof.s1.columns"];
  EXPECT_GT(full["t_us"].get<double>(), 0.0);
  EXPECT_GE(full["write_index"].get<uint64_t>(), 1u);
  EXPECT_TRUE(r["fifos"]["top.edflow.abmof.s1.offset"]["first_full"].is_null());
  // A PE outside the stages: its II is its cost.
  EXPECT_EQ(r["pes"]["top.davis_controller.dvs_state_machine"]["service_cycles"]["source"], "ii");
}

TEST(Service, TheSummaryNamesTheBoundAndBothStalls) {
  const std::string out = edflow::test::run_tool("run --input " + kSample).text;
  EXPECT_NE(out.find("bounding PE of top.edflow (most work): " + kReorder1 + ": service II"), std::string::npos)
      << out;
  EXPECT_NE(out.find("per matched item"), std::string::npos) << out;
  EXPECT_NE(out.find("starved"), std::string::npos) << out;
  EXPECT_NE(out.find("backpr."), std::string::npos) << out;
}

TEST(Service, FirstDropIsReportedWithItsEvent) {
  // The recording 1000 times faster into a 20-deep DVS FIFO (almost full
  // at 2), the sensor's backlog unbounded: the DVS state machine drops.
  const json r = edflow::test::run_edflow("--input " + kSample +
                                          " --time-scale 1000 --set aer.sensor_backlog=1048576"
                                          " --set aer.dvs_fifo_depth=20");
  ASSERT_FALSE(r.is_discarded());
  bool seen = false;
  for (const auto& d : r["drops"]) {
    if (d["count"].get<uint64_t>() == 0) {
      EXPECT_TRUE(d["first"].is_null()) << d;
      continue;
    }
    seen = seen || d["place"] == "top.davis_controller.dvs_state_machine";
    EXPECT_GE(d["first"]["t_us"].get<double>(), 0.0) << d;
    EXPECT_LT(d["first"]["event_index"].get<uint64_t>(), r["run"]["events_in"].get<uint64_t>()) << d;
  }
  EXPECT_TRUE(seen) << r["drops"];
}
