// The timed EFAST corner PEs (edflow.corner_detector = efast, chapter 4) in
// the virtual camera: their corner flags are the untimed EFAST's
// (reference/efast.h) event by event, on a real recording and on a
// synthetic stream; their cost comes out at the thesis's "either 100 ns or
// 200 ns" per event at 100 MHz (§4.4.3), from simulated time; the selection
// is a listed parameter and a wrong value is a clear error.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "io/event_stream.h"
#include "io/replay_filter.h"
#include "platforms/davis346zynq/sensor/stream_generator.h"
#include "reference/efast.h"
#include "tests/support/run_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kDemo = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";
// An ideal sensor interface and USB link: nothing is dropped before the IPs,
// so the timed EFAST sees every event the untimed one sees.
const std::string kIdealIo =
    " --set edflow.corner_detector=efast --set aer.row_cycles=1 --set aer.col_cycles=1"
    " --set aer.second_col_cycles=1 --set aer.sensor_backlog=1048576"
    " --set aer.dvs_fifo_depth=1048576 --set usb.bandwidth_mbyte_s=100000";

struct TimedRun {
  json report;
  std::vector<std::pair<int64_t, int>> rows;  // event index, corner flag
};

TimedRun run_timed(const std::string& args) {
  const fs::path rows = fs::temp_directory_path() / ("edflow_efast_rows_" + std::to_string(::getpid()) + ".csv");
  TimedRun r;
  r.report = edflow::test::run_edflow(args + kIdealIo + " --rows " + rows.string());
  std::ifstream f(rows);
  std::string line;
  std::getline(f, line);  // i,sfast_corner,abmof_word,rotation,valid,ofx,ofy
  while (std::getline(f, line)) {
    std::istringstream s(line);
    std::string i, corner;
    std::getline(s, i, ',');
    std::getline(s, corner, ',');
    r.rows.emplace_back(std::stoll(i), std::stoi(corner));
  }
  fs::remove(rows);
  return r;
}

// The untimed EFAST over the events the platform reads (its replay filter
// with default options: timestamps relative to the first event).
std::vector<int> untimed_flags(std::unique_ptr<edflow::io::EventReader> src) {
  edflow::io::ReplayFilter events(std::move(src), {});
  edflow::ref::Efast efast;
  std::vector<int> flags;
  std::vector<edflow::Event> buf(4096);
  while (size_t n = events.read(buf))
    for (size_t k = 0; k < n; ++k) flags.push_back(efast.process(buf[k]) ? 1 : 0);
  return flags;
}

void expect_same_corners(const TimedRun& timed, const std::vector<int>& untimed) {
  ASSERT_FALSE(timed.report.is_discarded());
  ASSERT_EQ(timed.rows.size(), untimed.size()) << "every event reaches the output";
  size_t corners = 0, differ = 0;
  for (auto& [i, flag] : timed.rows) {
    ASSERT_LT(static_cast<size_t>(i), untimed.size());
    differ += flag != untimed[static_cast<size_t>(i)];
    corners += flag;
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(corners, 0u) << "a stream without corners would check nothing";
  EXPECT_EQ(timed.report["output"]["efast"]["corners"].get<uint64_t>(), corners);
  EXPECT_EQ(timed.report["stats"]["top.edflow.efast.output_combine"]["corners"]["value"].get<uint64_t>(),
            corners);
}

double ns_per_event(const json& r, const std::string& pe) {
  const auto& s = r["stats"]["top.edflow." + pe];
  return s["work_time"]["value"].get<double>() / 1e3 / s["items_in"]["value"].get<double>();
}

// `edflow-vp ARGS`: its exit code and what it printed (both streams).
struct Shell {
  int code;
  std::string out;
};

Shell shell(const std::string& args) {
  const edflow::test::ToolOutput o = edflow::test::run_tool(args);
  return {o.code, o.text};
}

}  // namespace

TEST(EfastPlatform, CornersEqualTheUntimedEfastOnARealRecording) {
  const TimedRun timed = run_timed("--input " + kDemo);
  expect_same_corners(timed, untimed_flags(edflow::io::open_reader(kDemo)));
}

TEST(EfastPlatform, CornersEqualTheUntimedEfastOnASyntheticStream) {
  const std::string spec = "random:rate_meps=2,events=200000,seed=7";
  const TimedRun timed = run_timed("--generate " + spec);
  expect_same_corners(timed, untimed_flags(std::make_unique<edflow::davis::StreamGenerator>(spec)));
}

TEST(EfastPlatform, CostsOneHundredOrTwoHundredNanosecondsPerEvent) {
  // Saturated (replayed 1000 times faster), so the EFAST PEs are busy back to back.
  const json r = edflow::test::run_edflow("--input " + kDemo + " --time-scale 1000" + kIdealIo);
  ASSERT_FALSE(r.is_discarded());
  ASSERT_EQ(r["config"]["clock_mhz"]["value"].get<double>(), 100.0);
  // rwSAE and sortedIdx set the pace: 10 cycles for an event whose inner
  // circle holds no streak, 19 for one tested on both circles, 2 at the border.
  // On average (border events are 1 % of demo01) inside the thesis's range.
  for (const char* pe : {"efast.rw_sae", "efast.sorted_idx"}) {
    const double ns = ns_per_event(r, pe);
    EXPECT_GE(ns, 100.0) << pe;
    EXPECT_LE(ns, 200.0) << pe;
  }
  for (const char* pe : {"efast.check_idx", "efast.output_combine"})
    EXPECT_LT(ns_per_event(r, pe), ns_per_event(r, "efast.rw_sae")) << pe;
  const auto& cycles = r["stats"]["top.edflow.efast.rw_sae"]["event_cycles"];
  uint64_t inner_only = 0, both = 0;
  for (auto& [value, count] : cycles["histogram"].get<std::vector<std::pair<double, uint64_t>>>()) {
    EXPECT_TRUE(value == 2 || value == 10 || value == 19) << value << " cycles";
    if (value == 10) inner_only = count;
    if (value == 19) both = count;
  }
  EXPECT_GT(inner_only, 0u);
  EXPECT_GT(both, 0u);
  EXPECT_EQ(both, r["stats"]["top.edflow.efast.rw_sae"]["outer_passes"]["value"].get<uint64_t>());
  // The whole camera moves no faster than its corner PE allows.
  const double events = r["run"]["events_in"].get<double>();
  EXPECT_GE(r["run"]["simulated_time_s"].get<double>() * 1e9 / events, ns_per_event(r, "efast.rw_sae"));
  // Its memory is in the report: 2 RAMs of 4086 x 1024 bits.
  EXPECT_EQ(r["output"]["efast"]["sae"]["words_per_ram"].get<int>(), 4086);
  EXPECT_EQ(r["output"]["efast"]["sae"]["bram18k"].get<int>(), 512);
}

TEST(EfastPlatform, SfastStaysTheDefaultAndEfastIsAListedChoice) {
  const Shell p = shell("params");
  ASSERT_EQ(p.code, 0) << p.out;
  EXPECT_NE(p.out.find("edflow.corner_detector"), std::string::npos);
  EXPECT_NE(p.out.find("efast.timing.read_npc"), std::string::npos);
  EXPECT_NE(p.out.find("efast.sae.row_words"), std::string::npos);
  const json r = edflow::test::run_edflow("--generate random:rate_meps=1,events=2000");
  ASSERT_FALSE(r.is_discarded());
  EXPECT_EQ(r["config"]["edflow.corner_detector"]["value"], "sfast");
  EXPECT_TRUE(r["stats"].contains("top.edflow.sfast.rw_sae"));
  EXPECT_FALSE(r["stats"].contains("top.edflow.efast.rw_sae"));
  EXPECT_FALSE(r["output"].contains("efast"));
}

TEST(EfastPlatform, AnUnknownCornerDetectorIsAClearError) {
  const Shell s = shell("run --quiet --generate random:events=10 --set edflow.corner_detector=harris");
  EXPECT_NE(s.code, 0);
  EXPECT_NE(s.out.find("edflow.corner_detector"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("sfast, efast"), std::string::npos) << s.out;
}

TEST(EfastPlatform, PowerIsNotModelledForEfastAndSaysSo) {
  const Shell s = shell("run --quiet --power --generate random:events=1000" + kIdealIo);
  EXPECT_NE(s.code, 0);
  EXPECT_NE(s.out.find("no resource or power model"), std::string::npos) << s.out;
}

TEST(EfastPlatform, ReadingMorePixelsACycleThanTheSaePortsIsAClearError) {
  const Shell s = shell("run --quiet --generate random:events=10 --set edflow.corner_detector=efast"
                                " --set efast.sae.ports=single --set efast.timing.read_npc=2");
  EXPECT_NE(s.code, 0);
  EXPECT_NE(s.out.find("efast.timing.read_npc"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("efast.sae.ports"), std::string::npos) << s.out;
}
