// FlowRun in SFAST mode on the golden synthetic square: the corners, vectors
// and slices the as-built hardware produces (golden README counts), and the
// flow the slice clock makes of them, equal to the rotation words' flow.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "io/event_stream.h"
#include "metrics/flow_run.h"

namespace edflow::metrics {
namespace {

TEST(FlowRunGolden, SfastModeReproducesTheAsBuiltCountsOnTheSyntheticSquare) {
  const std::string path = std::string(EDFLOW_SHARED_DIR) + "/golden/synthetic_square.events.csv.gz";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found";
  auto reader = io::open_reader(path);
  FlowRun run(CornerMode::Sfast, PipelineConfig{});
  std::vector<Event> buf(8192);
  // The square moves at (+100, +50) px/s: use that as the truth everywhere.
  while (size_t n = reader->read(buf))
    for (size_t i = 0; i < n; ++i) run.process(buf[i], synth::Velocity{100, 50});
  const AccuracyReport r = run.report();
  EXPECT_EQ(r.events, 100000u);
  EXPECT_EQ(run.corners(), 4999u);  // golden README: corners, valid vectors, rotations
  EXPECT_EQ(r.valid, 4426u);
  EXPECT_EQ(run.slices(), 11u);
  EXPECT_EQ(run.interval_mismatches(), 0u);  // reference and slice clock agree
  // All vectors are (-4, -2) over ~38 ms slice intervals (slice_clock_test).
  EXPECT_NEAR(r.flow_x.mean, 104.46, 0.01);
  EXPECT_NEAR(r.flow_y.mean, 52.23, 0.01);
  EXPECT_LT(r.global_flow_error_pct, 10);
}

}  // namespace
}  // namespace edflow::metrics
