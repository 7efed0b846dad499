// Unit tests of ABMOF's last stages: coarse-to-fine composition, initial
// offsets, border and SAD checks, the result word, the feedback step, and
// the top level's modes (dense, closed loop, config register).
#include <gtest/gtest.h>

#include "reference/abmof_as_built.h"
#include "reference/sfast_as_built.h"
#include "tests/reference/scale_match_at.h"

namespace edflow::ref {
namespace {

using test::at;

TEST(InitOffset, TwiceTheOffsetPlusTheSeed) {
  InitOffset i1 = get_init_offset_for_next_scale(at(1, -1), InitOffset{}, nullptr);
  EXPECT_EQ(i1.dx, 2);
  EXPECT_EQ(i1.dy, -2);
  InitOffset i0 = get_init_offset_for_next_scale(at(-1, 2), i1, nullptr);
  EXPECT_EQ(i0.dx, 2);  // 2 * (-1 + 2)
  EXPECT_EQ(i0.dy, 0);  // 2 * (2 - 2)
  FindingLog log;
  InitOffset none = get_init_offset_for_next_scale(ScaleMatch{}, InitOffset{}, &log);
  EXPECT_EQ(none.dx, 8);  // code 0x3f decodes as (+4, +4)
  EXPECT_EQ(log.count(Quirk::AbmofInvalidScaleSeedsNext), 1u);
}

TEST(DensityCheck, CoarseToFineComposition) {
  DensityCheckConfig cfg;
  std::array<ScaleMatch, 3> m{at(3, -3), at(-2, 1), at(1, 2)};  // scales 0, 1, 2
  FlowDecision d = check_and_combine(cfg, 170, 130, m, {});
  ASSERT_TRUE(d.valid);
  EXPECT_EQ(d.ofx, 4 * 1 + 2 * -2 + 3);
  EXPECT_EQ(d.ofy, 4 * 2 + 2 * 1 - 3);
}

TEST(DensityCheck, BorderUsesTheInitialOffsets) {
  DensityCheckConfig cfg;
  std::array<ScaleMatch, 3> m{at(0, 0), at(0, 0), at(0, 0)};
  EXPECT_TRUE(check_and_combine(cfg, 24, 130, m, {}).valid);   // x/4 = 6 >= 6
  EXPECT_FALSE(check_and_combine(cfg, 23, 130, m, {}).valid);  // x/4 = 5
  // Scale 0 needs x + init - 15 >= 0: x = 30 with init -16 fails.
  std::array<InitOffset, 3> init{InitOffset{-16, 0}, InitOffset{}, InitOffset{}};
  FlowDecision d = check_and_combine(cfg, 30, 130, m, init);
  EXPECT_FALSE(d.valid);
  EXPECT_FALSE(d.inside[0]);
  EXPECT_TRUE(d.inside[2]);
}

TEST(DensityCheck, SadLimitIsExclusive) {
  DensityCheckConfig cfg;  // as built: 15 * b^2 (9375 at scale 0)
  std::array<ScaleMatch, 3> m{at(0, 0, 9374), at(0, 0), at(0, 0)};
  EXPECT_TRUE(check_and_combine(cfg, 170, 130, m, {}).valid);
  m[0].min_sad = 9375;
  EXPECT_FALSE(check_and_combine(cfg, 170, 130, m, {}).valid);
}

TEST(OutputWord, EncodingAndPriority) {
  EXPECT_EQ(encode_result_word(false, true, -4, -2), (17 * 43) + 19);
  EXPECT_EQ(encode_result_word(true, true, 1, 1), kWordRotation);  // the rotation wins
  EXPECT_EQ(encode_result_word(false, false, 1, 1), kWordNoFlow);
  for (int x = -21; x <= 21; ++x)
    for (int y = -21; y <= 21; ++y) {
      DecodedWord d = decode_result_word(encode_result_word(false, true, x, y));
      ASSERT_TRUE(d.valid);
      EXPECT_EQ(d.ofx, x);
      EXPECT_EQ(d.ofy, y);
    }
}

TEST(FeedbackControl, StepsTowardsTheTargetAtRotation) {
  FeedbackControl up(FeedbackConfig{});
  for (int i = 0; i < 10; ++i) up.update(true, 1, 1, false, nullptr);  // r^2 = 2 < 30
  EXPECT_TRUE(up.update(false, 0, 0, true, nullptr));
  EXPECT_EQ(up.threshold(), 700 + 700 * 3 / 64);
  EXPECT_EQ(up.vector_count(), 10u);
  EXPECT_EQ(up.radius_sum(), 20u);
  FeedbackControl down(FeedbackConfig{});
  down.update(true, 6, 0, true, nullptr);  // counted, then the rotation: 36 > 30
  EXPECT_EQ(down.threshold(), 700 - 700 * 3 / 64);
  FeedbackControl idle(FeedbackConfig{});
  EXPECT_FALSE(idle.update(false, 0, 0, true, nullptr));  // no vectors: no step
  EXPECT_EQ(idle.threshold(), 700);
}

TEST(FeedbackControl, ClampsAndWraps) {
  FeedbackConfig c;
  c.k_init = 1990;
  FeedbackControl f(c);
  f.update(true, 0, 1, true, nullptr);
  EXPECT_EQ(f.threshold(), 2000);
  FindingLog log;
  FeedbackControl w(FeedbackConfig{});
  for (int i = 0; i < 2000; ++i) w.update(true, 21, 21, false, &log);  // 882 each
  w.update(false, 0, 0, true, &log);
  EXPECT_EQ(w.radius_sum(), (2000u * 882u) & 0xffff);
  EXPECT_GT(log.count(Quirk::AbmofFeedbackSum16BitWrap), 0u);
}

TEST(FeedbackControl, ThesisVariantUsesMeanDistanceAndOneEighth) {
  FeedbackControl f(FeedbackConfig::thesis());
  for (int i = 0; i < 4; ++i) f.update(true, 6, 8, false, nullptr);  // d = 10 > 6.3
  f.update(false, 0, 0, true, nullptr);
  EXPECT_EQ(f.threshold(), 700 - 700 / 8);
}

TEST(AbmofAsBuilt, NonCornersSkipMatchingButAccumulate) {
  AbmofAsBuilt a;
  AbmofResult r = a.process(Event{5, 100, 100, 1}, false);
  EXPECT_FALSE(r.work.matched);
  EXPECT_EQ(r.work.scale[0].words_cleared, 2);
  EXPECT_EQ(r.word, kWordNoFlow);
  EXPECT_EQ(a.slices().pixel(0, 0, 100, 100), 1);
  AbmofResult c = a.process(Event{6, 100, 100, 1}, true);
  EXPECT_TRUE(c.work.matched);
  EXPECT_EQ(c.work.scale[0].words_cleared, 62);
  EXPECT_EQ(c.work.scale[1].words_cleared, 38);
  EXPECT_EQ(c.work.scale[2].words_cleared, 26);
  EXPECT_EQ(c.work.scale[0].words_read, 1 + 4 * 31);
}

TEST(AbmofAsBuilt, DenseModeMatchesEveryEvent) {
  AbmofConfig cfg;
  cfg.match.dense = true;
  AbmofAsBuilt a(cfg);
  EXPECT_TRUE(a.process(Event{5, 100, 100, 1}, false).work.matched);
}

TEST(AbmofAsBuilt, ConfigRegisterAreaThresholdIsSticky) {
  AbmofAsBuilt a;
  a.set_config((2u << 8) | 1u);  // bit 0: k = 2 from bits 23:8
  a.process(Event{1, 10, 10, 1}, false);
  a.process(Event{2, 10, 10, 1}, false);
  EXPECT_TRUE(a.process(Event{3, 10, 10, 1}, false).rotation);
  a.set_config(0);
  EXPECT_EQ(a.status().area_threshold, 2u);
}

TEST(AbmofAsBuilt, ClosedLoopRotatesWithTheFeedbackThreshold) {
  AbmofConfig cfg;
  cfg.feedback.closed_loop = true;
  cfg.feedback.k_init = 3;
  cfg.feedback.k_min = 1;
  AbmofAsBuilt a(cfg);
  for (int t = 1; t <= 3; ++t) a.process(Event{t, 10, 10, 1}, false);
  EXPECT_TRUE(a.process(Event{4, 10, 10, 1}, false).rotation);
}

}  // namespace
}  // namespace edflow::ref

namespace edflow::ref {
namespace {

TEST(AbmofConfig, ImpossibleValuesNameTheParameter) {
  AbmofConfig c;
  EXPECT_THROW(c.match.block.set(0, 33), std::invalid_argument);
  EXPECT_THROW(c.match.min_valid_fraction = 1.5, std::invalid_argument);
  EXPECT_THROW(c.feedback.step_den = 0, std::invalid_argument);
  c.match.block.set(0, 24);  // in range, but even
  EXPECT_THROW(AbmofAsBuilt{c}, std::invalid_argument);
  AbmofConfig k;
  k.feedback.k_min = 3000;
  try {
    AbmofAsBuilt a(k);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("feedback.k_min"), std::string::npos);
  }
}

TEST(AbmofConfig, ThesisPresetDiffersWhereTheThesisDoes) {
  AbmofConfig t = AbmofConfig::thesis();
  EXPECT_EQ(t.rotation.area_size_px, 32);
  EXPECT_EQ(t.rotation.max_duration_us, 100000);
  EXPECT_EQ(t.rotation.min_duration_us, 1000);
  EXPECT_TRUE(t.feedback.closed_loop);
  EXPECT_DOUBLE_EQ(t.match.min_valid_fraction, 0.10);
  EXPECT_DOUBLE_EQ(t.match.sad_limit_fraction, 0.5);
  AbmofConfig b;
  int n = 0;
  b.visit([&](const auto& p) { n += p.get() == p.default_value(); });
  int total = 0;
  b.visit([&](const auto&) { ++total; });
  EXPECT_EQ(n, total - 1);  // as built = defaults, except ABMOF's uint32 time compare
}

}  // namespace
}  // namespace edflow::ref

namespace edflow::ref {
namespace {

// Four timeout rotations bring slot 0 back as slice t: as built only the
// words the sweep reached are clear; with the thesis's full clear it is empty.
uint8_t pixel_after_four_rotations(SliceClear mode) {
  AbmofConfig c;
  c.clear = mode;
  AbmofAsBuilt a(c);
  a.process(Event{1, 200, 100, 1}, false);  // slot 0, column 200
  for (int r = 1; r <= 4; ++r) a.process(Event{r * 300000, 20, 20, 1}, false);
  EXPECT_EQ(a.rotator().write_slot(), 0);
  return a.slices().pixel(0, 0, 200, 100);
}

TEST(AbmofAsBuilt, SpareSliceClearing) {
  EXPECT_EQ(pixel_after_four_rotations(SliceClear::Incremental), 1);
  EXPECT_EQ(pixel_after_four_rotations(SliceClear::Full), 0);
}

TEST(SfastAsBuilt, SpareSliceClearing) {
  for (SliceClear mode : {SliceClear::Incremental, SliceClear::Full}) {
    SfastConfig c;
    c.clear = mode;
    SfastAsBuilt s(c);
    s.process(Event{1, 200, 100, 1});
    for (int r = 1; r <= 4; ++r) s.process(Event{r * 300000, 20, 20, 1});
    EXPECT_EQ(s.slice().pixel(0, 25, 50), mode == SliceClear::Full ? 0 : 1);
  }
}

}  // namespace
}  // namespace edflow::ref
