// abmof.scales = 1, 2, 3 in the virtual camera (3 as built; 1 and 2 are
// what-ifs of the multi-scale search, §3.2.4, §6.4.3): only the PEs and
// FIFOs of the scales that exist are built, and the timed camera computes
// exactly what the untimed reference (`edflow-vp golden --set`) computes,
// event by event, on a real recording, matching at the corners (as built)
// and at every event (dense). Out-of-range values are clear errors.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "tests/support/run_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kSample = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";
// Nothing dropped before the IPs, however slow dense matching makes them.
const std::string kIdealIo =
    " --set aer.row_cycles=1 --set aer.col_cycles=1 --set aer.second_col_cycles=1"
    " --set aer.sensor_backlog=1048576 --set aer.dvs_fifo_depth=1048576"
    " --set usb.bandwidth_mbyte_s=100000";

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

// `edflow-vp ARGS`: its exit code and what it printed (both streams).
std::pair<int, std::string> shell(const std::string& args) {
  const edflow::test::ToolOutput o = edflow::test::run_tool(args);
  return {o.code, o.text};
}

size_t valid_rows(const std::vector<std::string>& rows) {
  size_t n = 0;  // i,sfast_corner,abmof_word,rotation,valid,ofx,ofy
  for (size_t i = 1; i < rows.size(); ++i) {
    size_t c = 0;
    for (int k = 0; k < 4; ++k) c = rows[i].find(',', c) + 1;
    n += rows[i].compare(c, 1, "1") == 0;
  }
  return n;
}

struct Rows {
  std::vector<std::string> timed, untimed;
  json report;
};

Rows both(int scales, const std::string& sets) {
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(scales);
  const fs::path timed = fs::temp_directory_path() / ("edflow_scales_timed_" + tag + ".csv");
  const fs::path untimed = fs::temp_directory_path() / ("edflow_scales_untimed_" + tag + ".csv");
  const std::string set = fmt::format(" --set abmof.scales={}{}", scales, sets);
  Rows r;
  r.report = edflow::test::run_edflow("--input " + kSample + " --rows " + timed.string() + set + kIdealIo);
  const auto [rc, out] = shell("golden --input " + kSample + " --out " + untimed.string() + set);
  EXPECT_EQ(rc, 0) << out;
  r.timed = lines_of(timed);
  r.untimed = lines_of(untimed);
  fs::remove(timed);
  fs::remove(untimed);
  return r;
}

void expect_timed_equals_untimed(const std::string& sets) {
  std::vector<std::string> as_built;
  for (int n = 3; n >= 1; --n) {
    SCOPED_TRACE(fmt::format("abmof.scales={}{}", n, sets));
    const Rows r = both(n, sets);
    ASSERT_FALSE(r.report.is_discarded());
    ASSERT_GT(r.untimed.size(), 1000u);
    ASSERT_EQ(r.timed.size(), r.untimed.size());
    for (size_t i = 0; i < r.timed.size(); ++i)
      ASSERT_EQ(r.timed[i], r.untimed[i]) << "first difference at row " << i;
    // The matching PEs of scale s exist only for s < n.
    for (int s = 0; s < 3; ++s)
      for (const char* pe : {"rw_slices", "col_sad", "row_summer", "find_stream_min"})
        EXPECT_EQ(r.report["pes"].contains(fmt::format("top.edflow.abmof.s{}.{}", s, pe)), s < n)
            << "scale " << s << " " << pe;
    for (int s = 1; s < 3; ++s)
      EXPECT_EQ(r.report["pes"].contains(fmt::format("top.edflow.abmof.s{}.get_init_offset", s)), s < n);
    const size_t valid = valid_rows(r.timed);
    std::printf("abmof.scales=%d%s: %zu valid vectors of %zu events\n", n, sets.c_str(), valid,
                r.timed.size() - 1);
    EXPECT_GT(valid, 0u);
    if (n == 3) as_built = r.timed;
    else EXPECT_NE(r.timed, as_built) << "fewer scales must change the flow";
  }
}

}  // namespace

TEST(AbmofScales, TimedEqualsUntimedAtTheCorners) { expect_timed_equals_untimed(""); }

TEST(AbmofScales, TimedEqualsUntimedMatchingEveryEvent) {
  expect_timed_equals_untimed(" --set match.dense=true");
}

TEST(AbmofScales, OutOfRangeIsAClearError) {
  for (const char* bad : {"0", "4"}) {
    const auto [rc, out] = shell(std::string("run --quiet --generate random --set abmof.scales=") + bad);
    EXPECT_NE(rc, 0);
    EXPECT_NE(out.find("abmof.scales"), std::string::npos) << out;
    const auto [grc, gout] = shell("golden --input " + kSample + " --set abmof.scales=" + bad);
    EXPECT_NE(grc, 0);
    EXPECT_NE(gout.find("abmof.scales"), std::string::npos) << gout;
  }
  // golden takes the whole tree's names (docs/parameters.md) and refuses,
  // as run does, a radius the simulated matcher does not search.
  const auto [rc, out] = shell("golden --input " + kSample + " --set abmof.timing.radius=2");
  EXPECT_NE(rc, 0);
  EXPECT_NE(out.find("abmof.timing.radius"), std::string::npos) << out;
}
