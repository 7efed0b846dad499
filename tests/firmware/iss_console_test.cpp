// The ARM build of the firmware (build/edflow-firmware.elf, cross-compiled
// by the normal build) on the PS's instruction-set simulator against the
// host-compiled build: the console scripts, SD playback and EP0 give the
// same PL register values, rows and host file; the times differ only by
// the modelled CPU time (docs/firmware_iss.md gives the figures).
// Skipped, saying why, only when the cross compiler was absent.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>


#include <gtest/gtest.h>

#include "platforms/davis346zynq/ps/ps_iss.h"
#include "tests/firmware/camera_run.h"

using namespace edflow;
using nlohmann::json;

namespace {

const std::string kData = std::string(EDFLOW_SHARED_DIR) + "/data/";
const std::string kDemo = kData + "davis346-emlb-demo01.aedat4";
const std::string kSample = kData + "davis346-sample.aedat4";
constexpr double kSetKAtUs = 200'000;

#define REQUIRE_ELF()                                                                              \
  if (davis::shipped_firmware_elf().empty())                                                       \
  GTEST_SKIP() << "edflow-firmware.elf was not built (arm-none-eabi-gcc absent; setup.sh installs " \
                  "gcc-arm-none-eabi and libnewlib-arm-none-eabi)"

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

struct Pair {
  json arm, host;
  bool same_host_file = false;
};

// The same scenario on both builds.
Pair both(const std::string& name, const std::function<void(davis::RunRequest&, const std::string&)>& setup) {
  Pair p;
  std::string host_file[2];
  for (int i = 0; i < 2; ++i) {
    const std::string fw = i ? "host" : "";
    const std::string out = std::string(EDFLOW_BINARY_DIR) + "/" + name + (i ? "_host_" : "_arm_") +
                            std::to_string(::getpid()) + ".aedat4";
    (i ? p.host : p.arm) = test::run_camera(name + (i ? "_host" : "_arm"),
                                            [&](davis::RunRequest& req, const std::string& stem) {
                                              req.firmware = fw;
                                              req.host_output = out;
                                              setup(req, stem);
                                            });
    host_file[i] = slurp(out);
    std::filesystem::remove(out);
  }
  p.same_host_file = !host_file[0].empty() && host_file[0] == host_file[1];
  return p;
}

void expect_same_outputs(const Pair& p) {
  ASSERT_TRUE(p.arm["ok"].get<bool>()) << p.arm["error"];
  ASSERT_TRUE(p.host["ok"].get<bool>()) << p.host["error"];
  EXPECT_EQ(p.arm["report"]["output"]["ps"]["firmware"], "arm");
  EXPECT_EQ(p.host["report"]["output"]["ps"]["firmware"], "host");
  EXPECT_EQ(p.arm["report"]["output"]["registers"], p.host["report"]["output"]["registers"]);
  EXPECT_EQ(p.arm["rows"], p.host["rows"]) << "the rows differ";
  EXPECT_TRUE(p.same_host_file) << "the host files differ (or are empty)";
  EXPECT_EQ(p.arm["report"]["output"]["host"]["events"], p.host["report"]["output"]["host"]["events"]);
  EXPECT_GT(p.arm["report"]["output"]["ps"]["iss"]["instructions"].get<uint64_t>(), 1000u);
}

// The last write of a register on both paths: ARM later by the CPU time.
double arm_lag_us(const Pair& p, const std::string& reg) {
  const json& a = p.arm["report"]["output"]["ps"]["last_writes_us"];
  const json& h = p.host["report"]["output"]["ps"]["last_writes_us"];
  EXPECT_TRUE(a.contains(reg) && h.contains(reg)) << reg;
  return a.value(reg, 0.0) - h.value(reg, 0.0);
}

}  // namespace

TEST(IssConsole, ScriptSameRegistersRowsAndTimesLaterByTheCpuTime) {
  REQUIRE_ELF();
  const Pair p = both("iss_script", [](davis::RunRequest& req, const std::string& stem) {
    req.input = kDemo;
    test::write_file(req.console_script = stem + ".script",
                     "at 200 ms set k 1000\nat 250 ms show k\nat 300 ms set sfast_threshold 5\n"
                     "at 350 ms toggle sfast_output\n");
  });
  expect_same_outputs(p);
  const json& arm = p.arm["report"]["output"];
  EXPECT_EQ(arm["registers"]["abmof"]["area_threshold"], 1000);
  EXPECT_EQ(arm["registers"]["sfast"]["threshold"], 5);
  // The k reaches ABMOF after the 'j 1000 Enter' keys (5 bytes at 115200
  // baud: ~430 us) and the firmware's work on them.
  const double k_at = arm["ps"]["last_writes_us"]["abmof.config"];
  EXPECT_GT(k_at, kSetKAtUs + 400);
  EXPECT_LT(k_at, kSetKAtUs + 1000);
  const double lag = arm_lag_us(p, "abmof.config");
  EXPECT_GT(lag, 0.0) << "the ARM path's instructions take no time";
  EXPECT_LT(lag, 5.0) << "more than 5 us of CPU time for one key";
  EXPECT_GT(arm_lag_us(p, "sfast.config"), 0.0);
  // The console says the same, later by as little.
  const json& ca = arm["ps"]["console"];
  const json& ch = p.host["report"]["output"]["ps"]["console"];
  ASSERT_EQ(ca.size(), ch.size());
  for (size_t i = 0; i < ca.size(); ++i) {
    EXPECT_EQ(ca[i]["text"], ch[i]["text"]) << i;
    EXPECT_GE(ca[i]["t_us"].get<double>(), ch[i]["t_us"].get<double>()) << i;
  }
  // The ISS's own account: every console byte went through UART0's FIFO.
  const json& iss = arm["ps"]["iss"];
  size_t bytes = 0;
  for (auto& l : ca) bytes += l["text"].get<std::string>().size();
  EXPECT_GT(iss["uart"]["tx_bytes"].get<uint64_t>(), bytes);  // + CR LF
  EXPECT_EQ(iss["uart"]["rx_bytes"], arm["ps"]["uart"]["received"]);
  EXPECT_EQ(iss["mmio"]["abmof.config"]["writes"], 1);
  EXPECT_TRUE(iss["uart"]["baud_matches_line"].get<bool>()) << iss["uart"];
  EXPECT_GT(iss["polling"]["skipped_us"].get<double>(), 50'000.0);  // the menu at 115200 baud
  EXPECT_EQ(iss["error"], nullptr);
}

TEST(IssConsole, SdPlaybackSameOutputs) {
  REQUIRE_ELF();
  const Pair p = both("iss_sd", [](davis::RunRequest& req, const std::string& stem) {
    req.input = kSample;
    req.play_mode = "sd";
    test::write_file(req.console_script = stem + ".script", "at 10 ms show play_mode\n");
  });
  expect_same_outputs(p);
  const json& a = p.arm["report"]["output"]["ps"]["playback"];
  EXPECT_EQ(a, p.host["report"]["output"]["ps"]["playback"]);
  EXPECT_GT(a["events_pushed"].get<uint64_t>(), 1000u);
  EXPECT_GT(p.arm["report"]["output"]["ps"]["iss"]["sd_calls"].get<uint64_t>(), 0u);
}

TEST(IssConsole, UsbControlSameOutputs) {
  REQUIRE_ELF();
  const Pair p = both("iss_ep0", [](davis::RunRequest& req, const std::string& stem) {
    req.input = kDemo;
    test::write_file(req.usb_control = stem + ".usb",
                     "at 150 ms write sfast.config 0x504\nat 200 ms read abmof.area_threshold\n");
  });
  expect_same_outputs(p);
  // The same transfers and values; each completes at the PS's next idle
  // point, which the ARM firmware reaches later by its CPU time.
  json a = p.arm["report"]["output"]["ps"]["usb_control"], h = p.host["report"]["output"]["ps"]["usb_control"];
  ASSERT_EQ(a["transfers"].size(), 2u);
  ASSERT_EQ(h["transfers"].size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const double lag = a["transfers"][i]["completed_us"].get<double>() - h["transfers"][i]["completed_us"].get<double>();
    EXPECT_GE(lag, 0.0) << i;
    EXPECT_LT(lag, 5.0) << i;
    a["transfers"][i].erase("completed_us");
    h["transfers"][i].erase("completed_us");
  }
  EXPECT_EQ(a, h);
}
