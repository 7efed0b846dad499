// Unit tests of the multiscale slice memory: saturation, clearing, patches.
#include <array>
#include <vector>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "reference/multiscale_slices.h"

namespace edflow::ref {
namespace {

TEST(MultiscaleSlices, CountsSaturateAtFifteenOnEveryScale) {
  MultiscaleSlices m;
  for (int i = 0; i < 40; ++i)
    for (int s = 0; s < 3; ++s) m.accumulate(s, 2, 101, 57, true, nullptr);
  EXPECT_EQ(m.pixel(0, 2, 101, 57), 15);
  EXPECT_EQ(m.pixel(1, 2, 50, 28), 15);
  EXPECT_EQ(m.pixel(2, 2, 25, 14), 15);
  EXPECT_EQ(m.pixel(0, 1, 101, 57), 0);  // other slots untouched
  m.accumulate(0, 0, 3, 3, true, nullptr);
  EXPECT_EQ(m.pixel(0, 0, 3, 3), 1);
}

TEST(MultiscaleSlices, SignedPolarityOption) {
  MultiscaleSlices m(SlicePolarity::Signed);
  for (int i = 0; i < 12; ++i) m.accumulate(0, 0, 9, 9, false, nullptr);
  EXPECT_EQ(static_cast<int8_t>(m.pixel(0, 0, 9, 9)), -8);
  for (int i = 0; i < 20; ++i) m.accumulate(0, 0, 9, 9, true, nullptr);
  EXPECT_EQ(static_cast<int8_t>(m.pixel(0, 0, 9, 9)), 7);
  MatchPatch p = m.read_patch(0, 0, 1, 100, 100, InitOffset{}, 25, nullptr);
  EXPECT_TRUE(p.signed_counts);
}

TEST(MultiscaleSlices, ClearSweepsColumnsWordByWord) {
  MultiscaleSlices m;
  m.accumulate(0, 3, 2, 40, true, nullptr);  // column 2, word 1
  m.clear_next_words(0, 3, 2 * 16 + 1);  // columns 0, 1 and word 0 of column 2
  EXPECT_EQ(m.pixel(0, 3, 2, 40), 1);
  m.clear_next_words(0, 3, 1);
  EXPECT_EQ(m.pixel(0, 3, 2, 40), 0);
  EXPECT_EQ(m.clear_counter(0), 34u);
  // A full sweep of scale 0 is 8192 words: 4096 events at 2 words each.
  m.clear_next_words(0, 3, 8192 - 34);
  EXPECT_EQ(m.clear_counter(0), 0u);
}

// clear_next_words clears runs of words at once; word by word, counter
// value c is column (c / wpc) % width, word c % wpc of the scale. Fill
// every scale's spare slot, clear irregular amounts (across the end of the
// slot and of the 13-bit period) and check each pixel against that rule.
TEST(MultiscaleSlices, ClearRunsMatchTheWordByWordCounter) {
  MultiscaleSlices m;
  const SliceGeometry& g = m.geometry();
  std::array<uint32_t, 3> c{};
  for (int n : {1, 2, 62, 31, 300, 2047, 5000, 8191, 3, 9000}) {
    for (int s = 0; s < 3; ++s) {
      for (int x = 0; x < g.width(s); x += 3)
        for (int y = 0; y < g.height(s); y += 5) m.accumulate(s, 3, x << s, y << s, true, nullptr);
      std::vector<uint8_t> cleared(static_cast<size_t>(g.words(s)), 0);
      const auto words = static_cast<uint32_t>(g.words_per_column(s));
      for (int k = 0; k < n; ++k, c[s] = (c[s] + 1) % static_cast<uint32_t>(g.words(0)))
        cleared[((c[s] / words) % static_cast<uint32_t>(g.width(s))) * words + c[s] % words] = 1;
      m.clear_next_words(s, 3, n);
      ASSERT_EQ(m.clear_counter(s), c[s]);
      for (int x = 0; x < g.width(s); x += 3)
        for (int y = 0; y < g.height(s); y += 5)
          ASSERT_EQ(m.pixel(s, 3, x, y) == 0,
                    cleared[static_cast<size_t>(x) * words + static_cast<size_t>(y) / 32] == 1)
              << "scale " << s << " n " << n << " pixel " << x << "," << y;
    }
  }
}

// clear_next_words skips the clears of a slot it has swept completely since
// an event was last added there; against the plain definition (every clear
// by the counter rule, every event added): random events into any slot,
// clears of a spare slot that changes now and then, long runs of clears
// alone (the skipped ones), on a 128 x 128 slice (periods of 512 words).
TEST(MultiscaleSlices, SkippedClearsOfASweptSlotChangeNothing) {
  SliceGeometry g;
  g.x_bits = g.y_bits = 7;
  g.address_bits = 8;
  MultiscaleSlices m(SlicePolarity::Ignore, g);
  std::array<std::array<std::vector<uint8_t>, 4>, 3> plain;  // [scale][slot], [x][y]
  for (int s = 0; s < 3; ++s)
    for (auto& slot : plain[s]) slot.assign(static_cast<size_t>(g.width(s) * g.height(s)), 0);
  std::array<uint32_t, 3> counter{};
  std::mt19937 rng(4);
  uint8_t spare = 3;
  int checks = 0;
  for (int step = 0; step < 20000; ++step) {
    if (rng() % 500 == 0) spare = static_cast<uint8_t>(rng() % 4);
    const bool clears_only = (step / 1000) % 2 == 1;
    if (!clears_only || rng() % 50 == 0) {
      const uint8_t slot = static_cast<uint8_t>(rng() % 8 == 0 ? spare : rng() % 4);
      const uint32_t x = rng() % 128, y = rng() % 128;
      for (int s = 0; s < 3; ++s) {
        m.accumulate(s, slot, x, y, true, nullptr);
        uint8_t& p = plain[s][slot][(x >> s) * static_cast<uint32_t>(g.height(s)) + (y >> s)];
        if (p < 15) ++p;
      }
    }
    const int n = rng() % 4 == 0 ? static_cast<int>(rng() % 300) : 2;
    for (int s = 0; s < 3; ++s) {
      m.clear_next_words(s, spare, n);
      const auto wpc = static_cast<uint32_t>(g.words_per_column(s));
      for (int k = 0; k < n; ++k, counter[s] = (counter[s] + 1) % static_cast<uint32_t>(g.words(0))) {
        const uint32_t col = (counter[s] / wpc) % static_cast<uint32_t>(g.width(s)), word = counter[s] % wpc;
        std::fill_n(plain[s][spare].begin() + col * static_cast<uint32_t>(g.height(s)) + 32 * word, 32, 0);
      }
      ASSERT_EQ(m.clear_counter(s), counter[s]);
    }
    if (step % 97 == 0 || step == 19999) {
      ++checks;
      for (int s = 0; s < 3; ++s)
        for (uint8_t slot = 0; slot < 4; ++slot)
          for (int x = 0; x < g.width(s); ++x)
            for (int y = 0; y < g.height(s); ++y)
              ASSERT_EQ(m.pixel(s, slot, x, y), plain[s][slot][static_cast<size_t>(x * g.height(s) + y)])
                  << "step " << step << " scale " << s << " slot " << int{slot} << " pixel " << x << "," << y;
    }
  }
  EXPECT_GT(checks, 200);
}

TEST(MultiscaleSlices, PatchGeometryFollowsTheInitialOffset) {
  MultiscaleSlices m;
  // A ramp in the target slot (1) and a different ramp in the reference slot (0).
  for (int x = 0; x < 128; ++x)
    for (int y = 0; y < 128; ++y) {
      for (int k = 0; k < (x + y) % 7; ++k) m.accumulate(2, 1, x * 4, y * 4, true, nullptr);
      for (int k = 0; k < (x * 3 + y) % 5; ++k) m.accumulate(2, 0, x * 4, y * 4, true, nullptr);
    }
  const uint32_t ex = 40 * 4, ey = 30 * 4;
  InitOffset init{2, -1};
  MatchPatch p = m.read_patch(2, 0, 1, ex, ey, init, 7, nullptr);
  EXPECT_FALSE(p.out_of_range);
  for (int kx = 0; kx < 7; ++kx)
    for (int ky = 0; ky < 7; ++ky) EXPECT_EQ(p.ref[kx][ky], m.pixel(2, 0, 37 + kx, 27 + ky));
  for (int tx = 0; tx < 13; ++tx)
    for (int ty = 0; ty < 13; ++ty)
      EXPECT_EQ(p.tag[tx][ty], m.pixel(2, 1, 40 + 2 - 6 + tx, 30 - 1 - 6 + ty));
  EXPECT_EQ(p.ref[0][7], 0);  // lanes past b are zero
}

TEST(MultiscaleSlices, ReadsOutsideTheArrayAreFindings) {
  MultiscaleSlices m;
  FindingLog log;
  MatchPatch p = m.read_patch(0, 0, 1, 5, 5, InitOffset{}, 25, &log);
  EXPECT_TRUE(p.out_of_range);
  EXPECT_EQ(log.count(Quirk::AbmofSliceReadOutOfRange), 1u);
  MatchPatch q = m.read_patch(0, 0, 1, 100, 100, InitOffset{}, 25, &log);
  EXPECT_FALSE(q.out_of_range);
}

}  // namespace
}  // namespace edflow::ref
