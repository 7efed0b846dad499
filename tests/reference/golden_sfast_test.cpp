// SFAST as built against the golden corner flags, event by event.
#include <gtest/gtest.h>

#include "reference/sfast_as_built.h"
#include "tests/reference/golden_files.h"

namespace edflow::ref {
namespace {

void check_sfast(const std::string& name, uint64_t corners) {
  auto events = test::read_golden_events(name);
  auto rows = test::read_golden_rows(name);
  ASSERT_EQ(events.size(), rows.size());
  SfastAsBuilt sfast;
  size_t mismatches = 0;
  for (size_t i = 0; i < events.size(); ++i) {
    SfastResult r = sfast.process(events[i]);
    if (static_cast<int>(r.corner) != rows[i].sfast_corner && mismatches++ == 0)
      ADD_FAILURE() << name << ": first corner mismatch at event " << i << " (t=" << events[i].t_us
                    << " x=" << events[i].x << " y=" << events[i].y << "): model " << r.corner
                    << ", golden " << rows[i].sfast_corner;
  }
  EXPECT_EQ(mismatches, 0u) << name;
  EXPECT_EQ(sfast.status().corners, corners);
  EXPECT_EQ(sfast.status().events_in, events.size());
  EXPECT_EQ(sfast.status().events_out, 2 * events.size());
}

TEST(GoldenSfast, Sample) { check_sfast("davis346_sample", 1050); }
TEST(GoldenSfast, Emlb) { check_sfast("davis346_emlb_demo01", 50736); }
TEST(GoldenSfast, Synthetic) { check_sfast("synthetic_square", 4999); }

}  // namespace
}  // namespace edflow::ref
