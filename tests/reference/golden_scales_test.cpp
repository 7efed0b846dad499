// The untimed pipeline with abmof.scales = 1, 2, 3 on a golden stream: the
// rotations do not depend on the scales (the area grid counts scale-0
// pixels), a vector of n scales spans at most 3 (2^n - 1) pixels (radius 3
// at each, weighted 2^s), and 3 scales are the camera as built, row for row.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "reference/edflow_reference.h"
#include "tests/reference/golden_files.h"

namespace edflow::ref {
namespace {

TEST(GoldenScales, SyntheticSquare) {
  const auto ev = test::read_golden_events("synthetic_square");
  const auto golden = test::read_golden_rows("synthetic_square");
  ASSERT_EQ(ev.size(), golden.size());
  for (int n = 1; n <= 3; ++n) {
    SCOPED_TRACE(n);
    EdflowConfig cfg;
    cfg.abmof.scales = n;
    EdflowReference ref(cfg);
    const int reach = 3 * ((1 << n) - 1);
    uint64_t valid = 0, longest = 0;
    for (size_t i = 0; i < ev.size(); ++i) {
      const EdflowRow r = ref.process(ev[i]);
      ASSERT_EQ(r.abmof.rotation, golden[i].rotation != 0) << "event " << i;
      if (n == 3) {
        ASSERT_EQ(r.abmof.word, golden[i].abmof_word) << "event " << i;
      }
      if (!r.abmof.valid) continue;
      ++valid;
      ASSERT_LE(std::abs(r.abmof.ofx), reach) << "event " << i;
      ASSERT_LE(std::abs(r.abmof.ofy), reach) << "event " << i;
      longest = std::max<uint64_t>(longest, static_cast<uint64_t>(
                                                std::max(std::abs(r.abmof.ofx), std::abs(r.abmof.ofy))));
    }
    std::printf("synthetic_square, %d scale(s): %llu valid vectors, longest component %llu px (reach %d)\n",
                n, static_cast<unsigned long long>(valid), static_cast<unsigned long long>(longest), reach);
    EXPECT_GT(valid, 0u);
  }
}

}  // namespace
}  // namespace edflow::ref
