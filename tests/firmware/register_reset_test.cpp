// A register's reset value is its parameter's value (issue 19): the SFAST
// threshold, the area event count threshold k, the feedback's k at reset
// and its average target, set through the parameter tree, are what the
// firmware (the PS path) and the host (USB EP0 vendor requests, through
// the PL's AXI4-Lite interconnect) read before the IPs change them.
#include <gtest/gtest.h>

#include <string>

#include "platforms/davis346zynq/run_platform.h"
#include "tests/firmware/camera_run.h"

using namespace edflow;
using nlohmann::json;

namespace {

const std::string kInput = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";

// Values other than the as-built defaults (3, 700, 700, 30).
const std::vector<std::string> kSet{"sfast.threshold=5", "rotation.area_threshold=1000",
                                    "feedback.k_init=900", "feedback.target=40"};

json run(const std::string& name, const std::function<void(davis::RunRequest&, const std::string&)>& side) {
  return test::run_camera(name, [&](davis::RunRequest& req, const std::string& stem) {
    req.input = kInput;
    req.replay.to_us = 5'000;  // the reads come first; a short run is enough
    req.assignments = kSet;
    side(req, stem);
  });
}

}  // namespace

TEST(RegisterReset, HostReadsParameterValuesOverEp0) {
  const json j = run("reset_ep0", [](davis::RunRequest& req, const std::string& stem) {
    test::write_file(req.usb_control = stem + ".usb",
                     "at 0 ms read sfast.threshold\n"
                     "at 0 ms read sfast.area_threshold\n"
                     "at 0 ms read abmof.area_threshold\n"
                     "at 0 ms read abmof.feedback_threshold\n"
                     "at 0 ms read abmof.average_target\n");
  });
  ASSERT_TRUE(j["ok"].get<bool>()) << j["error"];
  const json& x = j["report"]["output"]["ps"]["usb_control"]["transfers"];
  ASSERT_EQ(x.size(), 5u);
  const int want[] = {5, 1000, 1000, 900, 40};
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(x[i]["handshake"], "ACK") << x[i]["register"];
    EXPECT_EQ(x[i]["value"], want[i]) << x[i]["register"] << " read at " << x[i]["completed_us"] << " us";
  }
}

TEST(RegisterReset, FirmwareReadsParameterValues) {
  const json j = run("reset_ps", [](davis::RunRequest& req, const std::string& stem) {
    req.firmware = "host";
    test::write_file(req.console_script = stem + ".script",
                     "at 0 ms show sfast_area_threshold\nat 0 ms show k\nat 0 ms show target\n");
  });
  ASSERT_TRUE(j["ok"].get<bool>()) << j["error"];
  std::string console;
  for (const json& l : j["report"]["output"]["ps"]["console"]) console += l["text"].get<std::string>() + "\n";
  EXPECT_NE(console.find("SFAST area cnt threshold: 1000"), std::string::npos) << console;
  EXPECT_NE(console.find("ABMOF area event cnt threshold: 1000"), std::string::npos) << console;
  EXPECT_NE(console.find("ABMOF average target value: 40"), std::string::npos) << console;
}
