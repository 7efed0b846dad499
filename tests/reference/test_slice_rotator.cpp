// Unit tests of SliceRotator: the as-built rotation rule and its variants.
#include <gtest/gtest.h>

#include "reference/slice_rotator.h"

namespace edflow::ref {
namespace {

SliceRotatorConfig with_threshold(int k) {
  SliceRotatorConfig c;
  c.area_threshold = k;
  return c;
}

TEST(SliceRotator, AreaFlagRotatesOnTheNextEvent) {
  SliceRotator r(with_threshold(3));
  EXPECT_FALSE(r.on_event(10, 10, 1, nullptr));
  EXPECT_FALSE(r.on_event(11, 12, 2, nullptr));
  EXPECT_FALSE(r.on_event(15, 15, 3, nullptr));  // third event in area (0,0): flag raised
  EXPECT_EQ(r.write_slot(), 0);
  EXPECT_TRUE(r.on_event(300, 200, 4, nullptr));  // rotates before counting this one
  EXPECT_EQ(r.write_slot(), 3);                   // the index counts down
  EXPECT_EQ(r.last_rotation_us(), 4);
  EXPECT_FALSE(r.on_event(10, 10, 5, nullptr));   // counters were cleared
}

TEST(SliceRotator, SixteenPixelAreasAsBuilt) {
  SliceRotator r(with_threshold(2));
  r.on_event(15, 0, 1, nullptr);
  EXPECT_FALSE(r.on_event(16, 0, 2, nullptr));  // next area: no flag
  EXPECT_FALSE(r.on_event(0, 0, 3, nullptr));   // second in area (0,0): flag
  EXPECT_TRUE(r.on_event(0, 0, 4, nullptr));
}

TEST(SliceRotator, ThirtyTwoPixelAreasInTheThesisVariant) {
  SliceRotatorConfig c = SliceRotatorConfig::thesis();
  c.area_threshold = 2;
  c.min_duration_us = 0;
  SliceRotator r(c);
  r.on_event(15, 0, 1, nullptr);
  r.on_event(16, 0, 2, nullptr);  // same 32x32 area: flag
  EXPECT_TRUE(r.on_event(100, 100, 3, nullptr));
}

TEST(SliceRotator, TimeoutCountsFromZero) {
  SliceRotator r(SliceRotatorConfig{});
  EXPECT_FALSE(r.on_event(1, 1, 299999, nullptr));
  EXPECT_TRUE(r.on_event(1, 1, 300000, nullptr));
  EXPECT_FALSE(r.on_event(1, 1, 599999, nullptr));
  EXPECT_TRUE(r.on_event(1, 1, 600000, nullptr));
  EXPECT_EQ(r.rotations(), 2u);
}

TEST(SliceRotator, DeltaTsStatusKeepsNineBits) {
  FindingLog log;
  SliceRotator r(SliceRotatorConfig{});
  log.set_event(7, 300000);
  r.on_event(1, 1, 300000, &log);
  EXPECT_EQ(r.delta_ts_status(), (300000u >> 9) & 0x1ff);  // 585 wraps to 73
  EXPECT_EQ(log.count(Quirk::AbmofDeltaTs9BitWrap), 1u);
  EXPECT_EQ(log.first_event(Quirk::AbmofDeltaTs9BitWrap), 7);
  SliceRotatorConfig fixed;
  fixed.delta_ts_9bit = false;
  SliceRotator f(fixed);
  f.on_event(1, 1, 300000, nullptr);
  EXPECT_EQ(f.delta_ts_status(), 585u);
}

TEST(SliceRotator, ConstantEventNumber) {
  SliceRotatorConfig c;
  c.mode = RotationMode::ConstantEventNumber;
  c.slice_events = 3;
  SliceRotator r(c);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(r.on_event(i * 40, 0, i + 1, nullptr));
  EXPECT_TRUE(r.on_event(0, 0, 4, nullptr));
}

TEST(SliceRotator, ConstantDuration) {
  SliceRotatorConfig c;
  c.mode = RotationMode::ConstantDuration;
  c.slice_duration_us = 1000;
  c.area_threshold = 1;  // ignored in this mode
  SliceRotator r(c);
  EXPECT_FALSE(r.on_event(0, 0, 999, nullptr));
  EXPECT_TRUE(r.on_event(0, 0, 1000, nullptr));
  EXPECT_FALSE(r.on_event(0, 0, 1999, nullptr));
  EXPECT_TRUE(r.on_event(0, 0, 2000, nullptr));
}

TEST(SliceRotator, MinimumDurationHoldsTheAreaTrigger) {
  SliceRotatorConfig c;
  c.area_threshold = 1;
  c.min_duration_us = 1000;
  SliceRotator r(c);
  EXPECT_FALSE(r.on_event(0, 0, 10, nullptr));
  EXPECT_FALSE(r.on_event(200, 200, 500, nullptr));  // flag raised, too early
  EXPECT_TRUE(r.on_event(300, 200, 1000, nullptr));
}

TEST(SliceRotator, UnsignedTimeCompareRotatesOnAStepBackwards) {
  SliceRotatorConfig c;
  c.unsigned_time_compare = true;  // ABMOF as built
  SliceRotator abmof(c);
  SliceRotator sfast(SliceRotatorConfig{});
  abmof.on_event(0, 0, 300000, nullptr);
  sfast.on_event(0, 0, 300000, nullptr);
  EXPECT_TRUE(abmof.on_event(0, 0, 299000, nullptr));
  EXPECT_FALSE(sfast.on_event(0, 0, 299000, nullptr));
}

TEST(SliceRotator, SliceTimeIsTheMeanOfFirstAndLastEvent) {
  SliceRotator r(SliceRotatorConfig{});
  r.on_event(0, 0, 100, nullptr);
  r.on_event(0, 0, 300, nullptr);
  EXPECT_DOUBLE_EQ(r.slice_time_us(0), 200.0);
  r.on_event(0, 0, 300000, nullptr);  // timeout: slot 3 starts here
  r.on_event(0, 0, 300100, nullptr);
  EXPECT_DOUBLE_EQ(r.slice_time_us(3), 300050.0);
  EXPECT_DOUBLE_EQ(r.slice_time_us(0), 200.0);
}

TEST(SliceRotatorConfig, RejectsImpossibleValues) {
  SliceRotatorConfig c;
  EXPECT_THROW(c.area_threshold = 0, std::invalid_argument);
  c.area_size_px = 24;
  try {
    SliceRotator r(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rotation.area_size_px"), std::string::npos);
  }
}

}  // namespace
}  // namespace edflow::ref
