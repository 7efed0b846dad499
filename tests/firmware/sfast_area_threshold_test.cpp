// SFAST's area event count threshold status register (0x44) follows the k
// in use: the HLS preProcessStream stores glSFASTAreaCntThr into the status
// on every event, and the thesis's console shows it ('t', Appendix A.5).
// After the console's `set k` (firmware writes SFAST's config, bit 3) a bus
// read, from the PS or from the host over EP0, gives the new k, not the
// reset value.
#include <gtest/gtest.h>

#include <string>

#include "platforms/davis346zynq/run_platform.h"
#include "tests/firmware/camera_run.h"

using namespace edflow;
using nlohmann::json;

namespace {

const std::string kInput = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";

}  // namespace

TEST(SfastAreaThreshold, BusReadsAfterSetKGiveTheNewK) {
  const json j = test::run_camera("sfast_area_k", [](davis::RunRequest& req, const std::string& stem) {
    req.input = kInput;
    req.firmware = "host";
    req.replay.to_us = 150'000;  // events after the write update the status
    test::write_file(req.console_script = stem + ".script",
                     "at 20 ms set k 1000\nat 100 ms show sfast_area_threshold\n");
    test::write_file(req.usb_control = stem + ".usb", "at 100 ms read sfast.area_threshold\n");
  });
  ASSERT_TRUE(j["ok"].get<bool>()) << j["error"];
  std::string console;
  for (const json& l : j["report"]["output"]["ps"]["console"]) console += l["text"].get<std::string>() + "\n";
  EXPECT_NE(console.find("SFAST area cnt threshold: 1000"), std::string::npos) << console;
  const json& x = j["report"]["output"]["ps"]["usb_control"]["transfers"];
  ASSERT_EQ(x.size(), 1u);
  EXPECT_EQ(x[0]["value"], 1000) << "sfast.area_threshold read at " << x[0]["completed_us"] << " us";
}
