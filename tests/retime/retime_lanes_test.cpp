// The multi-lane pass (retime_chain_many, chain_retimer.h) against one
// retime_chain per configuration: on both shared recordings (the windows
// retime_equivalence uses), for seeded random configurations, each lane's
// report JSON must be byte-identical to its single pass's, and each flagged
// lane's change (event, place, reason, events re-timed) the same. Lanes
// that differ in FIFO depths only (one cost group), in their costs (NPC,
// the PL clock, II parameters), mixed, and with ABMOF's half-full skip
// (a pass of its own).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/param_tree.h"
#include "platforms/davis346zynq/camera_params.h"
#include "platforms/davis346zynq/platform_config.h"
#include "platforms/davis346zynq/work_recording.h"
#include "retime/back_end_retimer.h"
#include "retime/chain_retimer.h"
#include "tests/support/lcg.h"
#include "tests/support/run_tool.h"

namespace {

using namespace edflow;
namespace fs = std::filesystem;
using Sets = std::vector<std::string>;

// The recordings' windows (retime_equivalence.py RECORDINGS).
const std::map<std::string, std::string> kWindows = {
    {"demo01", "davis346-emlb-demo01.aedat4 --from 100000 --to 130000 --time-scale 4"},
    {"sample", "davis346-sample.aedat4 --to 60000"},
    // ABMOF's half-full skip (thesis §3.2.5), as retime_equivalence records it.
    {"demo01_skip", "davis346-emlb-demo01.aedat4 --from 100000 --to 130000 --time-scale 4 --set "
                    "abmof.skip_when_half_full=true"}};
const std::string kSkip = "abmof.skip_when_half_full=true";

// The work trace of the as-built run on a recording's window, recorded once.
const retime::WorkTrace& trace(const std::string& rec) {
  static std::map<std::string, retime::WorkTrace> traces;
  if (auto it = traces.find(rec); it != traces.end()) return it->second;
  const fs::path p = fs::temp_directory_path() / ("edflow_lanes_test_" + std::to_string(::getpid()) + rec + ".work");
  const auto out = test::run_tool("run -q -i " + std::string(EDFLOW_SHARED_DIR) + "/data/" + kWindows.at(rec) +
                                  " --record-work " + p.string() + " -r /dev/null");
  if (out.code != 0) throw std::runtime_error("recording " + rec + " failed: " + out.text);
  auto& t = traces.emplace(rec, retime::WorkTrace::load(p.string())).first->second;
  fs::remove(p);
  return t;
}

std::string pick(test::Lcg& g, const std::string& name, const std::vector<std::string>& values) {
  return name + "=" + values[g.next(values.size())];
}

// Depths only (retime_equivalence's choices): the IP's FIFOs, its input's
// full level, the output, USB and DVS FIFOs. Small DVS or USB FIFOs flag at 4x.
Sets depth_sets(test::Lcg& g) {
  Sets s = {pick(g, "edflow.fifo.sfast_stream", {"1", "2", "3", "10", "40"}),
            pick(g, "edflow.fifo.abmof_input", {"1", "2", "5", "70", "300"}),
            pick(g, "edflow.fifo.abmof_event", {"1", "2", "4", "30"}),
            pick(g, "edflow.fifo.abmof_column", {"1", "2", "3", "8"}),
            pick(g, "edflow.fifo.output", {"1", "2", "4", "20", "64"}),
            pick(g, "edflow.fifo.ip_input", {"1003", "1024", "4096"}),
            pick(g, "aer.dvs_fifo_depth", {"64", "300", "2048", "8192"})};
  const std::vector<std::string> usb = {"5", "13", "40", "200", "1000", "16384"};
  const std::string depth = usb[g.next(usb.size())];
  s.push_back("usb.fifo_depth=" + depth);
  s.push_back("usb.throttle_level=" + std::to_string(std::stoi(depth) / 2 + static_cast<int>(g.next(std::stoul(depth) / 2))));
  return s;
}

// What the cost formulas read, and the clock: every lane its own group.
Sets cost_sets(test::Lcg& g) {
  return {pick(g, "sfast.timing.rw_ii", {"1", "7", "12"}),
          pick(g, "sfast.timing.npc", {"1", "2", "4", "16"}),
          pick(g, "sfast.timing.pre_ii", {"1", "5", "9", "30"}),
          pick(g, "abmof.timing.rotator_ii", {"1", "5", "11"}),
          pick(g, "abmof.timing.colsad_overhead[2]", {"0", "4", "70"}),
          pick(g, "abmof.timing.feedback_ii", {"1", "8", "12"}),
          pick(g, "abmof.timing.stream_lead", {"1", "3", "20"}),
          pick(g, "match.npc[0]", {"1", "3", "5"}),
          pick(g, "clock_mhz", {"80", "100", "125", "150"})};
}

struct Config {
  retime::ChainParams chain;
  retime::BackEndParams back;
};

Config config(const retime::WorkTrace& t, const Sets& sets) {
  davis::PlatformConfig cfg;
  ParamTree tree;
  davis::configure(cfg, tree, {"as-built", "", "", sets});
  Sets back;  // the function parameter is the trace's, not one to re-time
  for (const auto& s : sets)
    if (s != kSkip) back.push_back(s);
  return {davis::chain_params(cfg), retime::back_end_params(t, back)};
}

// K lanes in one pass against K single passes; the counts of re-timed and
// flagged lanes, so a test can require both to occur.
std::pair<size_t, size_t> same_as_single(const std::string& rec, const std::vector<Sets>& lanes) {
  const retime::WorkTrace& t = trace(rec);
  std::vector<retime::ChainParams> chain;
  std::vector<retime::BackEndParams> back;
  for (const Sets& s : lanes) {
    const Config c = config(t, s);
    chain.push_back(c.chain);
    back.push_back(c.back);
  }
  const std::vector<retime::Retimed> many = retime::retime_chain_many(t, chain, back);
  EXPECT_EQ(many.size(), lanes.size());
  size_t timed = 0, flagged = 0;
  for (size_t k = 0; k < lanes.size() && k < many.size(); ++k) {
    std::string what = rec + " lane " + std::to_string(k) + ":";
    for (const auto& s : lanes[k]) what += " " + s;
    SCOPED_TRACE(what);
    const retime::Retimed one = retime::retime_chain(t, chain[k], back[k]);
    EXPECT_EQ(many[k].events, one.events);
    EXPECT_EQ(many[k].changed.has_value(), one.changed.has_value());
    if (many[k].changed.has_value() != one.changed.has_value()) continue;
    if (one.changed) {
      ++flagged;
      EXPECT_EQ(many[k].changed->event_index, one.changed->event_index);
      EXPECT_EQ(many[k].changed->ip_output, one.changed->ip_output);
      EXPECT_EQ(many[k].changed->place, one.changed->place);
      EXPECT_EQ(many[k].changed->reason, one.changed->reason);
    } else {
      ++timed;
      EXPECT_EQ(many[k].report.dump(), one.report.dump());
    }
  }
  return {timed, flagged};
}

class Lanes : public ::testing::TestWithParam<std::string> {};

TEST_P(Lanes, DepthsOnlyShareOneGroup) {
  test::Lcg g{22};
  std::vector<Sets> lanes = {{}};  // as built among them
  for (int k = 0; k < 11; ++k) lanes.push_back(depth_sets(g));
  const auto [timed, flagged] = same_as_single(GetParam(), lanes);
  EXPECT_GT(timed, 1u);
}

TEST_P(Lanes, DifferentCostsAndMixedGroups) {
  test::Lcg g{2212};
  std::vector<Sets> lanes;
  for (int k = 0; k < 6; ++k) {
    Sets s = cost_sets(g);
    lanes.push_back(s);
    // Two more of the same costs at other depths: groups of three.
    for (int d = 0; d < 2; ++d) {
      Sets more = s;
      for (auto& x : depth_sets(g)) more.push_back(x);
      lanes.push_back(more);
    }
  }
  const auto [timed, flagged] = same_as_single(GetParam(), lanes);
  EXPECT_GT(timed, 1u);
}

// Lanes one cost parameter apart (each its own group: sharing a cost
// across them would be wrong), and the PL clock, which changes no cost
// in cycles (shared with the as-built lane).
TEST_P(Lanes, OneCostApartAreNotShared) {
  const auto [timed, flagged] = same_as_single(
      GetParam(), {{}, {"sfast.timing.rw_ii=12"}, {"sfast.timing.npc=1"}, {"sfast.timing.pre_rotation_ii=200"},
                   {"abmof.timing.rotator_ii=11"}, {"abmof.timing.rowsum_overhead[0]=40"}, {"abmof.timing.stream_lead=20"},
                   {"match.npc[0]=3"}, {"clock_mhz=125"}, {"clock_mhz=80", "edflow.fifo.abmof_event=1"}});
  EXPECT_GT(timed, 5u);
}

// Lanes that flag (front-end losses, a USB FIFO holding the IP back) stop;
// the others go on to the same reports.
TEST(Lanes, FlaggedLanesStopAndTheOthersGoOn) {
  const std::vector<Sets> lanes = {
      {"usb.bandwidth_mbyte_s=12.25"}, {}, {"usb.fifo_depth=5", "usb.throttle_level=3"}, {"edflow.fifo.abmof_event=1"},
      {"aer.sensor_backlog=16", "aer.row_cycles=14"}, {"edflow.fifo.sfast_stream=1", "edflow.fifo.output=1"},
      {"aer.sensor_backlog=16", "aer.row_cycles=14", "edflow.fifo.abmof_event=1"}};
  const auto [timed, flagged] = same_as_single("demo01", lanes);
  EXPECT_GE(flagged, 2u);
  EXPECT_GE(timed, 2u);
}

// ABMOF's half-full skip (thesis variant) gets a pass of its own among the lanes.
TEST(Lanes, HalfFullSkipLanesTakeTheirOwnPass) {
  const auto [timed, flagged] = same_as_single("demo01_skip", {{kSkip},
                                                               {kSkip, "edflow.fifo.abmof_input=2"},
                                                               {kSkip, "abmof.timing.colsad_overhead[0]=60"},
                                                               {kSkip, "edflow.fifo.sfast_stream=1"},
                                                               {}});
  EXPECT_GE(flagged, 1u);  // a skip the recording did not have
  EXPECT_GE(timed, 2u);
}

TEST(Lanes, RefusesUnequalConfigurationCounts) {
  const retime::WorkTrace& t = trace("sample");
  const Config c = config(t, {});
  EXPECT_THROW(retime::retime_chain_many(t, {c.chain, c.chain}, {c.back}), std::invalid_argument);
  EXPECT_TRUE(retime::retime_chain_many(t, {}, {}).empty());
}

INSTANTIATE_TEST_SUITE_P(Recordings, Lanes, ::testing::Values("demo01", "sample"));

}  // namespace
