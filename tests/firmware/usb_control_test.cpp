// Endpoint 0 vendor requests from the host reach the PL's registers
// (thesis §5.3.5): control transfers in 125 us microframes, through the
// AXI4-Lite interconnect, taking effect when the transfer completes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "common/event.h"
#include "io/event_stream.h"
#include "platforms/davis346zynq/run_platform.h"
#include "platforms/davis346zynq/pl/usb_control_endpoint.h"
#include "platforms/davis346zynq/host/usb_control_script.h"
#include "tests/firmware/camera_run.h"

using namespace edflow;
using nlohmann::json;

namespace {

const std::string kInput = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";

json run(const std::string& name, const std::string& usb_script) {
  return test::run_camera(name, [&](davis::RunRequest& req, const std::string& stem) {
    req.input = kInput;
    if (!usb_script.empty()) test::write_file(req.usb_control = stem + ".usb", usb_script);
  });
}

}  // namespace

TEST(UsbControl, VendorWriteChangesOutputFromItsCompletion) {
  const json base = run("usb_baseline", "");
  // SFAST config: bit 2 takes the threshold 7 from bits 15:8.
  const json j = run("usb_threshold", "at 150 ms write sfast.config 0x704\nat 300 ms read sfast.threshold\n");
  ASSERT_TRUE(base["ok"].get<bool>());
  ASSERT_TRUE(j["ok"].get<bool>());
  const json& xfers = j["report"]["output"]["ps"]["usb_control"]["transfers"];
  ASSERT_EQ(xfers.size(), 2u);
  EXPECT_EQ(xfers[0]["handshake"], "ACK");
  EXPECT_EQ(xfers[0]["register"], "sfast.config");
  EXPECT_EQ(xfers[0]["setup"]["bmRequestType"], 0x40);
  // Setup at the 150 ms microframe, then data and status one microframe each.
  EXPECT_DOUBLE_EQ(xfers[0]["setup_us"].get<double>(), 150'000.0);
  const double done = xfers[0]["completed_us"].get<double>();
  EXPECT_GE(done, 150'250.0);
  EXPECT_LT(done, 150'260.0);
  EXPECT_EQ(xfers[1]["handshake"], "ACK");
  EXPECT_EQ(xfers[1]["value"], 7) << "the read-back threshold";
  EXPECT_EQ(j["report"]["output"]["registers"]["sfast"]["threshold"], 7);

  const auto& a = base["rows"];
  const auto& b = j["rows"];
  ASSERT_EQ(a.size(), b.size());
  size_t first = SIZE_MAX, n = 0;
  for (size_t i = 1; i < a.size(); ++i)
    if (a[i] != b[i]) {
      if (first == SIZE_MAX) first = i - 1;
      ++n;
    }
  ASSERT_NE(first, SIZE_MAX) << "the vendor write had no effect";
  const auto t = test::event_times(kInput);
  ASSERT_LT(first, t.size());
  // Events reach SFAST a few us after the sensor: allow 1 ms of pipeline.
  EXPECT_GE(t[first], static_cast<int64_t>(done) - 1000) << "output changed before the transfer completed";
  EXPECT_GT(n, 10u);
}

TEST(UsbControl, UnknownAddressAndReadOnlyWritesAreStalled) {
  const json j = run("usb_stall",
                     "at 10 ms write 0x43C70010 1\n"
                     "at 20 ms write sfast.threshold 5\n"
                     "at 30 ms read abmof.area_threshold\n");
  ASSERT_TRUE(j["ok"].get<bool>());
  const json& u = j["report"]["output"]["ps"]["usb_control"];
  EXPECT_EQ(u["stalled"], 2);
  EXPECT_EQ(u["acked"], 1);
  const json& x = u["transfers"];
  EXPECT_EQ(x[0]["handshake"], "STALL");
  EXPECT_TRUE(x[0]["register"].is_null());
  EXPECT_NE(x[0]["stall_reason"].get<std::string>().find("no register at 0x43c70010"), std::string::npos);
  EXPECT_EQ(x[1]["handshake"], "STALL");
  EXPECT_NE(x[1]["stall_reason"].get<std::string>().find("read-only"), std::string::npos);
  EXPECT_EQ(x[2]["handshake"], "ACK");
  EXPECT_EQ(x[2]["value"], 700);
  // A STALL ends the transfer in its data stage.
  EXPECT_DOUBLE_EQ(x[0]["completed_us"].get<double>(), 10'125.0);
}

TEST(UsbControlScript, BadLinesAreErrorsNamingTheLine) {
  auto error_of = [](const std::string& text) {
    try {
      davis::parse_usb_control_script(text, "s.usb");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("# ok\nat 1 ms write sfast.bogus 3\n").find("s.usb:2: unknown register 'sfast.bogus'"),
            std::string::npos);
  EXPECT_NE(error_of("at 1 ms poke sfast.config 3\n").find("s.usb:1: expected"), std::string::npos);
  EXPECT_NE(error_of("at 1 hours read sfast.config\n").find("s.usb:1: time unit"), std::string::npos);
  EXPECT_NE(error_of("at 1 ms write sfast.config 0x1FFFFFFFF\n").find("s.usb:1: value"), std::string::npos);
  const auto ok = davis::parse_usb_control_script("at 2 ms read abmof.area_threshold\nat 1 ms write 0x43C50010 4\n");
  ASSERT_EQ(ok.size(), 2u);
  EXPECT_EQ(ok[0].address, 0x43C50010u);  // in time order
  EXPECT_TRUE(ok[0].write);
  EXPECT_EQ(ok[1].address, 0x43C60020u);
  const auto setup = davis::vendor_setup(ok[1]);
  EXPECT_EQ(setup.bm_request_type, 0xC0);
  EXPECT_EQ(setup.w_value, 0x0020);
  EXPECT_EQ(setup.w_index, 0x43C6);
  EXPECT_EQ(setup.w_length, 4);
}
