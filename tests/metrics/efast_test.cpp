// EFAST on hand-made timestamp surfaces: a corner's newest quadrant is a
// streak on both circles, an edge's newest half-plane is too long.
#include <gtest/gtest.h>

#include <functional>

#include "reference/efast.h"

namespace edflow::ref {
namespace {

constexpr int cx = 50, cy = 40;

// Old events everywhere around (cx, cy), then newer ones, all at one time
// (a raster of rising times would itself make streaks), where newer(dx, dy).
void paint(Efast& f, const std::function<bool(int, int)>& newer, uint8_t pol = 1) {
  for (int dy = -6; dy <= 6; ++dy)
    for (int dx = -6; dx <= 6; ++dx)
      f.process(Event{1, uint16_t(cx + dx), uint16_t(cy + dy), pol});
  for (int dy = -6; dy <= 6; ++dy)
    for (int dx = -6; dx <= 6; ++dx)
      if (newer(dx, dy) && (dx || dy)) f.process(Event{10, uint16_t(cx + dx), uint16_t(cy + dy), pol});
}

TEST(Efast, QuadrantOfNewTimestampsIsACorner) {
  Efast f;
  paint(f, [](int dx, int dy) { return dx <= 0 && dy <= 0; });
  const uint64_t before = f.corners();
  EXPECT_TRUE(f.process(Event{1000, cx, cy, 1}));
  EXPECT_EQ(f.corners(), before + 1);
}

TEST(Efast, HalfPlaneOfNewTimestampsIsAnEdgeNotACorner) {
  Efast f;
  paint(f, [](int dx, int) { return dx <= 0; });
  EXPECT_FALSE(f.process(Event{1000, cx, cy, 1}));
}

TEST(Efast, NarrowWedgeFailsTheOuterStreakMinimum) {
  // Only the ray dx == 0, dy < 0 plus its neighbours on circle 3: a streak
  // of 3 on the inner circle, but 3 < 4 on the outer circle.
  Efast f;
  paint(f, [](int dx, int dy) { return dy < 0 && std::abs(dx) <= 1 && dy >= -3; });
  EXPECT_FALSE(f.process(Event{1000, cx, cy, 1}));
}

TEST(Efast, UniformSurfaceAndOtherPolarityAreNotCorners) {
  Efast f;
  paint(f, [](int, int) { return false; });
  EXPECT_FALSE(f.process(Event{1000, cx, cy, 1}));
  Efast g;
  paint(g, [](int dx, int dy) { return dx <= 0 && dy <= 0; }, 0);  // the corner is OFF events
  EXPECT_FALSE(g.process(Event{1000, cx, cy, 1}));                  // an ON event sees an old SAE
  EXPECT_TRUE(g.process(Event{1001, cx, cy, 0}));
}

TEST(Efast, BorderEventsAreNeverCorners) {
  Efast f;
  EXPECT_FALSE(f.process(Event{5, 3, 100, 1}));
  EXPECT_FALSE(f.process(Event{5, 342, 100, 1}));
  EXPECT_FALSE(f.process(Event{5, 100, 256, 1}));
  EXPECT_FALSE(f.process(Event{5, 400, 100, 1}));  // outside the sensor: ignored
}

}  // namespace
}  // namespace edflow::ref
