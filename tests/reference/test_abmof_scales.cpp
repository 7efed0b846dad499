// abmof.scales below the as-built 3 (what-ifs of the multi-scale search,
// §3.2.4, §6.4.3): the search starts at scale n-1 with a zero initial
// offset, each scale seeds the next finer one, only the scales that exist
// are checked, and the vector is sum(2^s OF_s) over them.
#include <gtest/gtest.h>

#include "reference/abmof_as_built.h"
#include "tests/reference/scale_match_at.h"

namespace edflow::ref {
namespace {

using test::at;

TEST(AbmofScales, VectorIsTheWeightedSumOverTheScalesThatExist) {
  DensityCheckConfig cfg;
  // Scale 2 found nothing: with 3 scales that rejects the vector; with 2 it
  // does not exist.
  const std::array<ScaleMatch, 3> m{at(3, -3), at(-2, 1), ScaleMatch{}};
  EXPECT_FALSE(check_and_combine(cfg, 170, 130, m, {}).valid);
  cfg.scales = 2;
  FlowDecision two = check_and_combine(cfg, 170, 130, m, {});
  ASSERT_TRUE(two.valid);
  EXPECT_EQ(two.ofx, 2 * -2 + 3);
  EXPECT_EQ(two.ofy, 2 * 1 - 3);
  cfg.scales = 1;
  FlowDecision one = check_and_combine(cfg, 170, 130, m, {});
  ASSERT_TRUE(one.valid);
  EXPECT_EQ(one.ofx, 3);
  EXPECT_EQ(one.ofy, -3);
}

TEST(AbmofScales, OnlyTheBordersAndSadLimitsOfTheScalesThatExistApply) {
  DensityCheckConfig cfg;
  const std::array<ScaleMatch, 3> m{at(0, 0), at(0, 0), at(0, 0, 800)};  // over scale 2's 735
  EXPECT_FALSE(check_and_combine(cfg, 170, 130, m, {}).valid);
  cfg.scales = 2;
  EXPECT_TRUE(check_and_combine(cfg, 170, 130, m, {}).valid);
  // x = 20: scale 0 needs x - 15 >= 0 (inside); scale 1 x/2 - 9 >= 0 (inside);
  // scale 2 x/4 - 6 >= 0 (outside).
  const std::array<ScaleMatch, 3> z{at(0, 0), at(0, 0), at(0, 0)};
  cfg.scales = 3;
  EXPECT_FALSE(check_and_combine(cfg, 20, 130, z, {}).valid);
  cfg.scales = 2;
  EXPECT_TRUE(check_and_combine(cfg, 20, 130, z, {}).valid);
  EXPECT_FALSE(check_and_combine(cfg, 16, 130, z, {}).valid);  // x/2 = 8 < 9
  cfg.scales = 1;
  EXPECT_TRUE(check_and_combine(cfg, 16, 130, z, {}).valid);
}

// A moving bar: each scale's slices get what they would as built; the
// search starts at the coarsest scale that exists, from offset 0.
TEST(AbmofScales, SearchStartsAtTheCoarsestScaleWithZeroOffset) {
  for (int n = 1; n <= 3; ++n) {
    SCOPED_TRACE(n);
    AbmofConfig cfg;
    cfg.scales = n;
    cfg.match.dense = true;
    AbmofAsBuilt a(cfg);
    EXPECT_EQ(a.scales(), n);
    EXPECT_EQ(a.slices().scales(), n);
    AbmofResult r;
    int64_t t = 1;
    for (int slice = 0; slice < 3; ++slice) {
      for (int k = 0; k < 800; ++k)  // 800 > k = 700 events in one area: a rotation
        r = a.process(Event{t++, static_cast<uint16_t>(160 + 2 * slice + k % 3),
                            static_cast<uint16_t>(120 + k % 20), 1},
                      false);
    }
    ASSERT_TRUE(r.work.matched);
    EXPECT_EQ(r.init[static_cast<size_t>(n - 1)].dx, 0);
    EXPECT_EQ(r.init[static_cast<size_t>(n - 1)].dy, 0);
    for (int s = n - 1; s > 0; --s) {
      const InitOffset next = get_init_offset_for_next_scale(
          r.scale[static_cast<size_t>(s)], r.init[static_cast<size_t>(s)], nullptr);
      EXPECT_EQ(r.init[static_cast<size_t>(s - 1)].dx, next.dx) << "scale " << s;
      EXPECT_EQ(r.init[static_cast<size_t>(s - 1)].dy, next.dy) << "scale " << s;
    }
    for (int s = 0; s < 3; ++s) {
      const auto& w = r.work.scale[static_cast<size_t>(s)];
      if (s < n) {
        EXPECT_GT(w.sad_ops, 0u) << "scale " << s;
        EXPECT_EQ(w.words_written, 1) << "scale " << s;
      } else {  // no slice RAM and no matcher: no work, no result
        EXPECT_EQ(w.sad_ops, 0u) << "scale " << s;
        EXPECT_EQ(w.words_written, 0) << "scale " << s;
        EXPECT_EQ(w.words_read, 0) << "scale " << s;
        EXPECT_FALSE(r.scale[static_cast<size_t>(s)].found()) << "scale " << s;
      }
    }
  }
}

TEST(AbmofScales, OutOfRangeNamesTheParameter) {
  AbmofConfig c;
  for (int bad : {0, 4}) {
    try {
      c.scales = bad;
      FAIL() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("abmof.scales"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(MultiscaleSlices(SlicePolarity::Ignore, SliceGeometry{}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace edflow::ref
