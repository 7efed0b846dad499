// SD-card playback end to end (thesis A.5 play modes): the PS firmware
// reads the card's file in packets of "events per packet" and pushes each
// event over AXI4-Lite into eventsGeneratorViaFile; the stream switch
// feeds that generator to SFAST/ABMOF instead of the DVS.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "common/event.h"
#include "io/event_stream.h"
#include "platforms/davis346zynq/pl/generator_word.h"
#include "platforms/davis346zynq/run_platform.h"
#include "tests/firmware/camera_run.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;

namespace {

const std::string kData = std::string(EDFLOW_SHARED_DIR) + "/data/";
const std::string kSample = kData + "davis346-sample.aedat4";
const std::string kDemo = kData + "davis346-emlb-demo01.aedat4";

uint64_t events_in(const std::string& path) {
  auto r = io::open_reader(path);
  std::vector<Event> buf(4096);
  uint64_t n = 0;
  while (size_t k = r->read(buf)) n += k;
  return n;
}

// One run in its own process: the report and the per-event rows.
json run(const std::string& name, const std::function<void(davis::RunRequest&)>& setup,
         const std::string& script = "", bool expect_ok = true) {
  json out = test::run_camera(name, [&](davis::RunRequest& req, const std::string& stem) {
    if (!script.empty()) test::write_file(req.console_script = stem + ".script", script);
    setup(req);
  });
  if (expect_ok) {
    EXPECT_TRUE(out.value("ok", false)) << out.value("error", std::string());
  }
  return out;
}

const json& live_sample() {
  static const json j = run("playback_live", [](davis::RunRequest& q) { q.input = kSample; });
  return j;
}

const json& sd_sample() {
  static const json j = run("playback_sd", [](davis::RunRequest& q) {
    q.input = kSample;
    q.play_mode = "sd";
  });
  return j;
}

}  // namespace

TEST(Playback, DeliversTheLiveEventsToSfastAndAbmof) {
  const auto& live = live_sample()["rows"];
  const auto& sd = sd_sample()["rows"];
  ASSERT_GT(live.size(), 1000u);
  ASSERT_EQ(sd.size(), live.size()) << "playback must deliver every event of the file";
  size_t differ = 0;
  for (size_t i = 1; i < live.size(); ++i) differ += live[i] != sd[i];
  EXPECT_EQ(differ, 0u) << "same events, same timestamps: same corners and flow";
  const json& out = sd_sample()["report"]["output"];
  EXPECT_EQ(out["play_mode"]["live_events"], 0);
  EXPECT_EQ(out["play_mode"]["playback_events"].get<uint64_t>(), live.size() - 1);
  EXPECT_FALSE(live_sample()["report"]["output"].contains("play_mode")) << "a live run has no playback path";
}

TEST(Playback, PsPushPathReportsPacketsEventsAndTime) {
  const uint64_t n = events_in(kSample);
  const json& p = sd_sample()["report"]["output"]["ps"]["playback"];
  // Default 1000 events per packet, and one last read that finds the end.
  EXPECT_EQ(p["packets"].get<uint64_t>(), (n + 999) / 1000 + 1);
  EXPECT_EQ(p["events_read"].get<uint64_t>(), n);
  EXPECT_EQ(p["events_pushed"].get<uint64_t>(), n);
  EXPECT_EQ(p["events_overwritten"], 0);
  // Three AXI4-Lite writes per event, each at least the PS-to-PL latency.
  EXPECT_GE(p["push_busy_us"].get<double>(), n * 3 * 0.150);
  EXPECT_GT(p["sd_busy_us"].get<double>(), 0.0);
}

TEST(Playback, PacketSizeChangesPsActivity) {
  // Boot live, set 250 events per packet, then switch to playback.
  const json j = run("playback_250", [](davis::RunRequest& q) {
    q.input = kSample;
    q.play_mode = "live";
    q.sd_files = {kSample};
  }, "at 0 us set events_per_packet 250\nat 2 ms toggle play_mode\n");
  const uint64_t n = events_in(kSample);
  const json& p = j["report"]["output"]["ps"]["playback"];
  const json& p1000 = sd_sample()["report"]["output"]["ps"]["playback"];
  EXPECT_EQ(p["packets"].get<uint64_t>(), (n + 249) / 250 + 1);
  EXPECT_EQ(p["events_pushed"].get<uint64_t>(), n);
  // The card costs ps.sd_packet_us (200) more per extra packet.
  const double extra = (p["packets"].get<double>() - p1000["packets"].get<double>()) * 200.0;
  EXPECT_NEAR(p["sd_busy_us"].get<double>() - p1000["sd_busy_us"].get<double>(), extra, 1.0);
}

TEST(Playback, ScriptSwitchTakesEffectFromItsTime) {
  constexpr double kSwitchUs = 100'000;
  const json live = run("playback_demo_live", [](davis::RunRequest& q) { q.input = kDemo; });
  const json j = run("playback_switch", [](davis::RunRequest& q) {
    q.input = kDemo;
    q.sd_files = {kSample};
  }, "at 100 ms toggle play_mode\n");
  const json& pm = j["report"]["output"]["play_mode"];
  ASSERT_FALSE(pm["first_playback_us"].is_null()) << "no played event reached the IPs";
  EXPECT_GE(pm["first_playback_us"].get<double>(), kSwitchUs);
  EXPECT_EQ(pm["playback_events"].get<uint64_t>(), events_in(kSample));
  // The rows before the switch are the live run's.
  const auto& a = live["rows"];
  const auto& b = j["rows"];
  size_t first = 0;
  while (first + 1 < std::min(a.size(), b.size()) && a[first + 1] == b[first + 1]) ++first;
  ASSERT_LT(first + 1, a.size()) << "the switch had no effect";
  // Rows follow the input 1:1 up to the first difference: its event came
  // after the switch (allow 1 ms of pipeline).
  auto reader = io::open_reader(kDemo);
  std::vector<Event> buf(4096);
  std::vector<int64_t> t;
  while (size_t k = reader->read(buf))
    for (size_t i = 0; i < k; ++i) t.push_back(buf[i].t_us);
  ASSERT_LT(first, t.size());
  EXPECT_GE(t[first] - t.front(), static_cast<int64_t>(kSwitchUs) - 1000) << "output changed before the switch";
  // While the switch takes input 1 the DVS FIFO is not read: it fills and
  // the DVS state machine drops live events, as on the camera.
  uint64_t dvs_drops = 0;
  for (auto& d : j["report"]["drops"])
    if (d["reason"] == "dvs_fifo_full") dvs_drops = d["count"].get<uint64_t>();
  EXPECT_GT(dvs_drops, 0u);
  EXPECT_LT(pm["live_events"].get<uint64_t>(), a.size() - 1);
}

TEST(Playback, MissingSdFileIsAnErrorNamingIt) {
  auto r = test::run_isolated([] {
    davis::RunRequest req;
    req.progress = false;
    req.input = kSample;
    req.sd_files = {kData + "no-such-file.aedat4"};
    try {
      davis::run_platform(req);
    } catch (const std::exception& e) {
      return json{{"error", e.what()}};
    }
    return json{{"error", ""}};
  });
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NE(r.value["error"].get<std::string>().find("no-such-file.aedat4"), std::string::npos)
      << r.value["error"];
}

TEST(GeneratorWord, AsBuiltBitPositions) {
  const Event e{123456, 345, 259, 1};
  const uint64_t w = davis::encode_generator_word(e, 0);
  EXPECT_EQ(w >> 32, 123456u);
  EXPECT_EQ((w >> 12) & 1023, 345u);
  EXPECT_EQ((w >> 22) & 511, 259u);
  EXPECT_EQ((w >> 11) & 1, 1u);
  EXPECT_EQ(davis::decode_generator_word(w), e);
  EXPECT_THROW(davis::encode_generator_word(Event{0, 1024, 0, 0}, 7), std::invalid_argument);
  EXPECT_THROW(davis::encode_generator_word(Event{int64_t{1} << 32, 0, 0, 0}, 7), std::invalid_argument);
}

TEST(Playback, UnreadableSdFileEndsTheRunWithAnErrorNamingIt) {
  const std::string bad = std::string(EDFLOW_BINARY_DIR) + "/playback_bad_" + std::to_string(::getpid()) + ".csv";
  {
    std::ofstream f(bad);
    f << "# sensor_size 346 260\nt_us,x,y,p\n";
    for (int i = 0; i < 3000; ++i) f << i * 10 << "," << i % 346 << "," << i % 260 << "," << i % 2 << "\n";
    f << "30000,12,oops,1\n";  // a bad line at line 3003
  }
  const json j = run("playback_bad", [&](davis::RunRequest& q) {
    q.input = bad;
    q.play_mode = "sd";
  }, "", false);
  std::filesystem::remove(bad);
  EXPECT_FALSE(j["ok"].get<bool>());
  const std::string err = j["error"].get<std::string>();
  EXPECT_NE(err.find("playback_bad_"), std::string::npos) << err;
  EXPECT_NE(err.find("line 3003"), std::string::npos) << err;
  EXPECT_EQ(j["report"]["run"]["status"], "input_error");
  const auto& console = j["report"]["output"]["ps"]["console"];
  EXPECT_NE(console.dump().find("SD card file 0 cannot be read, play mode: live"), std::string::npos);
}

// The smart-FIFO rule (DESIGN.md): decoupling changes speed, not results,
// with the switch between the two sources too.
TEST(Playback, SameRowsAndStatisticsWithoutDecoupling) {
  auto switched = [](const std::string& name, const char* quantum) {
    return run(name, [quantum](davis::RunRequest& q) {
      q.input = kSample;
      q.sd_files = {kSample};
      q.assignments = {std::string("quantum_us=") + quantum};
    }, "at 50 ms toggle play_mode\n");
  };
  const json a = switched("playback_q0", "0");
  const json b = switched("playback_q1000", "1000");
  EXPECT_GT(a["report"]["output"]["play_mode"]["playback_events"].get<uint64_t>(), 0u);
  EXPECT_EQ(a["rows"], b["rows"]);
  EXPECT_EQ(a["report"]["stats"], b["report"]["stats"]);
  EXPECT_EQ(a["report"]["drops"], b["report"]["drops"]);
}

// The generator and its two FIFOs are the PL's, under the top as the block
// diagram has them (sim/block.h), not at the root of the hierarchy.
TEST(Playback, GeneratorIsNamedUnderTheTop) {
  const json& stats = sd_sample()["report"]["stats"];
  for (const char* name : {"top.events_generator", "top.events_generator.input", "top.events_generator.out"})
    EXPECT_TRUE(stats.contains(name)) << name;
  for (auto& [path, group] : stats.items())
    EXPECT_NE(path.rfind("events_generator", 0), 0u) << path << " is at the root of the hierarchy";
}
