// Issue 18, "Lost or destroyed data", end to end: no command may destroy a
// recording or leave a half-written file under an output's name, and a path
// that cannot be written is an error before the run, not after it.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/outputs/command_runner.h"

namespace fs = std::filesystem;
using namespace edflow::test;
using nlohmann::json;

namespace {

const std::string kSample = kData + "/davis346-sample.aedat4";

std::string copy_sample(const ScratchDir& d, const std::string& name) {
  fs::copy_file(kSample, d.file(name));
  return d.file(name);
}

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

}  // namespace

TEST(Outputs, RunRefusesToWriteOverItsInput) {
  ScratchDir d;
  const std::string rec = copy_sample(d, "rec.aedat4");
  fs::create_symlink(rec, d.file("link.aedat4"));
  const std::string before = slurp(rec);
  for (const std::string opt : {"--report", "--rows", "--host-output"})
    for (const std::string& out : {rec, d.file("link.aedat4")}) {
      const auto r = run_vp("run -q -i " + rec + " " + opt + " " + out);
      EXPECT_NE(r.code, 0) << opt << " " << out;
      EXPECT_TRUE(has(r.err, opt + " " + out + ": is the same file as the input --input")) << r.err;
      ASSERT_TRUE(slurp(rec) == before) << opt << " " << out << " destroyed the recording";
    }
}

TEST(Outputs, TwoOutputsOnOneFileAreRefused) {
  ScratchDir d;
  const auto r = run_vp("run -q -i " + kSample + " --report " + d.file("f") + " --rows " + d.file("f"));
  EXPECT_NE(r.code, 0);
  EXPECT_TRUE(has(r.err, "--rows " + d.file("f") + ": is the same file as --report")) << r.err;
  EXPECT_FALSE(fs::exists(d.file("f")));
}

TEST(Outputs, ConvertRefusesToWriteOverItsInput) {
  ScratchDir d;
  const std::string rec = copy_sample(d, "rec.aedat4");
  fs::create_symlink(rec, d.file("link.aedat4"));
  const std::string before = slurp(rec);
  for (const std::string& out : {rec, d.file("link.aedat4")}) {
    const auto r = run_vp("convert " + rec + " " + out);
    EXPECT_NE(r.code, 0) << out;
    EXPECT_TRUE(has(r.err, "is the same file as the input IN")) << r.err;
    ASSERT_TRUE(slurp(rec) == before) << "convert X X destroyed the recording";
  }
  const auto g = run_vp("golden --input " + rec + " --out " + rec);
  EXPECT_NE(g.code, 0);
  EXPECT_TRUE(slurp(rec) == before);
}

TEST(Outputs, DevFullIsAnErrorForEveryOutput) {
  // (--host-output takes its format from the name: the full-disk case below.)
  for (const std::string opt : {"--rows", "--report"}) {
    const auto r = run_vp("run -q -i " + kSample + " " + opt + " /dev/full");
    EXPECT_NE(r.code, 0) << opt;
    EXPECT_TRUE(has(r.err, "/dev/full")) << opt << ": " << r.err;
  }
  const auto c = run_vp("convert " + kSample + " /dev/full --format csv");
  EXPECT_NE(c.code, 0);
  EXPECT_TRUE(has(c.err, "/dev/full")) << c.err;
}

TEST(Outputs, FullDiskLeavesThePreviousFilesAndAnError) {
  // A 64-block file size limit (SIGXFSZ ignored: writes fail with EFBIG)
  // stands in for a full disk; the rows file is about 100 KB.
  ScratchDir d;
  put(d.file("rows.csv"), "previous\n");
  put(d.file("out.csv"), "previous\n");
  const std::string limit = "trap \"\" XFSZ; ulimit -f 64;";
  const auto r = run_vp("run -q -i " + kSample + " --rows " + d.file("rows.csv"), limit);
  EXPECT_NE(r.code, 0);
  EXPECT_TRUE(has(r.err, d.file("rows.csv"))) << r.err;
  EXPECT_TRUE(slurp(d.file("rows.csv")) == "previous\n");
  put(d.file("h.aedat"), "previous\n");  // AEDAT 2.0, 8 bytes an event: over the limit
  const auto h = run_vp("run -q -i " + kSample + " --host-output " + d.file("h.aedat"), limit);
  EXPECT_NE(h.code, 0);
  EXPECT_TRUE(has(h.err, d.file("h.aedat"))) << h.err;
  EXPECT_TRUE(slurp(d.file("h.aedat")) == "previous\n");
  put(d.file("r.json"), "previous\n");
  const auto j = run_vp("run -q -i " + kSample + " --report " + d.file("r.json"), limit);
  EXPECT_NE(j.code, 0);
  EXPECT_TRUE(has(j.err, d.file("r.json"))) << j.err;
  EXPECT_TRUE(slurp(d.file("r.json")) == "previous\n") << "a truncated JSON report under its name";
  const auto c = run_vp("convert " + kSample + " " + d.file("out.csv"), limit);
  EXPECT_NE(c.code, 0);
  EXPECT_TRUE(has(c.err, d.file("out.csv"))) << c.err;
  EXPECT_TRUE(slurp(d.file("out.csv")) == "previous\n");
  const auto n = run_vp("convert " + kSample + " " + d.file("new.aedat4"), "trap \"\" XFSZ; ulimit -f 8;");
  EXPECT_NE(n.code, 0);
  EXPECT_FALSE(fs::exists(d.file("new.aedat4"))) << "a truncated recording would read as valid";
  EXPECT_EQ(d.entries(), 4u) << "no temporary left";
}

TEST(Outputs, ConvertStoppedByABadEventLeavesNoFile) {
  ScratchDir d;
  std::string csv = "i,t_us,x,y,p\n";
  for (int i = 0; i < 5000; ++i) csv += std::to_string(i) + "," + std::to_string(i * 10) + ",1,1,1\n";
  csv += "5000,5,1,1,1\n";  // back in time: convert stops here
  put(d.file("bad.csv"), csv);
  const auto r = run_vp("convert " + d.file("bad.csv") + " " + d.file("out.aedat4"));
  EXPECT_NE(r.code, 0);
  EXPECT_FALSE(fs::exists(d.file("out.aedat4"))) << "a header-only file reads as a valid empty recording";
  EXPECT_EQ(d.entries(), 1u);
}

TEST(Outputs, KillNineMidRunLeavesThePreviousRows) {
  ScratchDir d;
  put(d.file("rows.csv"), "previous\n");
  ToolOptions quiet;
  quiet.stderr_only = true;
  run_tool("run -q --generate random:rate_meps=1,events=20000000 --rows " + d.file("rows.csv") +
               " & pid=$!; sleep 2; kill -9 $pid; wait $pid",
           quiet);
  EXPECT_TRUE(slurp(d.file("rows.csv")) == "previous\n") << "kill -9 left a rows file cut mid-line";
}

TEST(Outputs, AnUnwritableOutputIsFoundBeforeTheRun) {
  // 50 M generated events take minutes: a refusal within seconds shows the
  // check comes first.
  for (const std::string opt : {"--report", "--power-timeline", "--rows", "--host-output"}) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_vp("run -q --generate random:rate_meps=1,events=50000000 " + opt +
                              " /no/such/folder/out",
                          "", 30);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.code, 1) << opt << ": " << r.err;
    EXPECT_LT(s, 10.0) << opt;
    EXPECT_TRUE(has(r.err, opt + " /no/such/folder/out: cannot be written: the folder /no/such/folder does not exist"))
        << r.err;
  }
}

TEST(Outputs, NonUtf8BytesDoNotLoseTheReport) {
  ScratchDir d;
  put(d.file("bad.csv"), "i,t_us,x,y,p\n0,0,1,1,1\n1,10,1,1,\xe9\n");
  const auto r = run_vp("run -q -i " + d.file("bad.csv") + " --report " + d.file("r.json"));
  EXPECT_EQ(r.code, 1) << r.err;
  const json j = json::parse(slurp(d.file("r.json")), nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << "the report is not JSON: " << slurp(d.file("r.json")).size() << " bytes";
  EXPECT_EQ(j["run"]["status"], "input_error");
  EXPECT_TRUE(has(j["run"]["error"].get<std::string>(), "line 3")) << j["run"]["error"];
  // A recording at a Latin-1 path.
  const std::string latin1 = copy_sample(d, "caf\xe9.aedat4");
  const auto l = run_vp("run -q -i " + latin1 + " --report " + d.file("l.json"));
  EXPECT_EQ(l.code, 0) << l.err;
  const json k = json::parse(slurp(d.file("l.json")), nullptr, false);
  ASSERT_FALSE(k.is_discarded());
  EXPECT_EQ(k["input"]["path"], d.file("caf\xef\xbf\xbd.aedat4")) << "the bad byte becomes U+FFFD";
  const auto i = run_vp("inspect --json " + latin1 + " > " + d.file("i.json"));
  EXPECT_EQ(i.code, 0) << i.err;
}
