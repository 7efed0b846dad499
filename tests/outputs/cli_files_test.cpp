// Issue 18, "Silently wrong", the command-line cases: a folder given as a
// file, a bridge port outside 0..65535, a script time that is not a finite
// time >= 0 are clear errors naming what and where, before any run.
#include <gtest/gtest.h>

#include "tests/outputs/command_runner.h"

using namespace edflow::test;

namespace {

const std::string kSample = kData + "/davis346-sample.aedat4";

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

}  // namespace

TEST(CliFiles, AFolderIsNotAConfigScriptOrControlFile) {
  ScratchDir d;
  for (const std::string opt : {"-c", "--config", "--script", "--usb-control", "--sd-file"}) {
    const auto r = run_vp("run -q -i " + kSample + " " + opt + " " + d.path.string(), "", 60);
    EXPECT_EQ(r.code, 1) << opt << ": " << r.err;
    EXPECT_TRUE(has(r.err, d.path.string() + ": is a folder, not a file")) << opt << ": " << r.err;
  }
}

TEST(CliFiles, BridgePortOutsideItsRangeIsRefused) {
  for (const std::string port : {"70000", "65536", "-1"}) {
    const auto r = run_vp("run -q -i " + kSample + " --bridge " + port, "", 60);
    EXPECT_NE(r.code, 0) << port;
    EXPECT_TRUE(has(r.err, "--bridge")) << port << ": " << r.err;
  }
}

TEST(CliFiles, ScriptTimesMustBeFiniteAndInRange) {
  ScratchDir d;
  for (const std::string t : {"inf", "nan", "-1", "1e300", "-inf", "5x"}) {
    put(d.file("keys.txt"), "at 1 ms show k\nat " + t + " s show k\n");
    const auto r = run_vp("run -q -i " + kSample + " --script " + d.file("keys.txt"), "", 60);
    EXPECT_EQ(r.code, 1) << t;
    EXPECT_TRUE(has(r.err, d.file("keys.txt") + ":2: time")) << t << ": " << r.err;
    put(d.file("ep0.txt"), "at 1 ms read sfast.config\nat " + t + " s read sfast.config\n");
    const auto u = run_vp("run -q -i " + kSample + " --usb-control " + d.file("ep0.txt"), "", 60);
    EXPECT_EQ(u.code, 1) << t;
    EXPECT_TRUE(has(u.err, d.file("ep0.txt") + ":2: time")) << t << ": " << u.err;
  }
}
