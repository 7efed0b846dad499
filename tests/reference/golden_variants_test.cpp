// How far the thesis variant is from the camera as built, on the golden
// streams: the figures for the issue note, printed as a table. The checks
// pin what must hold by construction (a stricter corner test only removes
// corners; every word is well-formed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "platforms/davis346zynq/camera_params.h"
#include "reference/edflow_reference.h"
#include "tests/reference/golden_files.h"

namespace edflow::ref {
namespace {

struct Figures {
  uint64_t corners_a = 0, corners_b = 0, corners_both = 0;
  uint64_t valid_a = 0, valid_b = 0, valid_both = 0, same_vector = 0, rotations_b = 0;
  uint64_t sfast_rotations_b = 0;
  double endpoint_diff = 0;  // summed over events valid in both, px
};

Figures compare(const std::vector<Event>& ev, const EdflowConfig& b_cfg) {
  EdflowReference a, b(b_cfg);
  Figures f;
  for (const Event& e : ev) {
    EdflowRow ra = a.process(e), rb = b.process(e);
    f.corners_a += ra.sfast.corner;
    f.corners_b += rb.sfast.corner;
    f.corners_both += ra.sfast.corner && rb.sfast.corner;
    f.valid_a += ra.abmof.valid;
    f.valid_b += rb.abmof.valid;
    f.rotations_b += rb.abmof.rotation;
    f.sfast_rotations_b += rb.sfast.pre.rotated;
    EXPECT_EQ(rb.sfast.pre.rotated, rb.abmof.rotation) << "SFAST and ABMOF must rotate together";
    EXPECT_LE(std::abs(rb.abmof.ofx), kMaxFlow);
    EXPECT_LE(std::abs(rb.abmof.ofy), kMaxFlow);
    if (ra.abmof.valid && rb.abmof.valid) {
      f.valid_both++;
      int dx = ra.abmof.ofx - rb.abmof.ofx, dy = ra.abmof.ofy - rb.abmof.ofy;
      f.same_vector += dx == 0 && dy == 0;
      f.endpoint_diff += std::sqrt(double(dx * dx + dy * dy));
    }
  }
  return f;
}

void print(const char* stream, const char* variant, const Figures& f) {
  std::printf("%-22s %-18s corners %6llu -> %6llu (both %6llu)  vectors %6llu -> %6llu "
              "(both %6llu, same %5.1f %%, mean endpoint diff %.2f px)  rotations %llu\n",
              stream, variant, (unsigned long long)f.corners_a, (unsigned long long)f.corners_b,
              (unsigned long long)f.corners_both, (unsigned long long)f.valid_a,
              (unsigned long long)f.valid_b, (unsigned long long)f.valid_both,
              f.valid_both ? 100.0 * double(f.same_vector) / double(f.valid_both) : 0.0,
              f.valid_both ? f.endpoint_diff / double(f.valid_both) : 0.0,
              (unsigned long long)f.rotations_b);
}

void run(const char* name) {
  auto ev = test::read_golden_events(name);
  // Each thesis choice alone, then all of them together.
  EdflowConfig rings;
  rings.sfast.rings = SfastRings::InnerAndOuter;
  Figures fr = compare(ev, rings);
  print(name, "both rings", fr);
  EXPECT_EQ(fr.corners_both, fr.corners_b) << "inner AND outer can only remove corners";
  EXPECT_LE(fr.corners_b, fr.corners_a);

  EdflowConfig density;
  density.abmof.match = BlockMatchConfig::thesis();
  Figures fd = compare(ev, density);
  print(name, "density checks", fd);
  EXPECT_EQ(fd.corners_a, fd.corners_b);

  // The as-built quirks fixed (the counters): do they change any output?
  EdflowConfig quirks;
  quirks.abmof.match.valid_count_9bit = false;
  quirks.abmof.match.zero_count_in_inner_loop = false;
  quirks.abmof.feedback.sums_16bit = false;
  Figures fq = compare(ev, quirks);
  print(name, "quirks fixed", fq);
  EXPECT_EQ(fq.corners_a, fq.corners_b);

  EdflowConfig full_clear;
  full_clear.sfast.clear = SliceClear::Full;
  full_clear.abmof.clear = SliceClear::Full;
  print(name, "full slice clear", compare(ev, full_clear));

  EdflowConfig areas;  // both IPs: SFAST follows ABMOF's rotation (with_shared_rotation)
  areas.abmof.rotation = SliceRotatorConfig::thesis();
  print(name, "32px areas, 1-100ms", compare(ev, areas));

  EdflowConfig feedback;
  feedback.abmof.feedback = FeedbackConfig::thesis();
  print(name, "closed feedback", compare(ev, feedback));

  // The whole variant as the commands apply it: scenarios/variants/thesis.toml.
  davis::PlatformConfig camera;
  ParamTree tree;
  davis::configure(camera, tree, {.variant = "thesis"});
  print(name, "thesis (all)", compare(ev, EdflowConfig{camera.edflow.sfast, camera.edflow.abmof}));
}

TEST(GoldenVariants, DavisSample) { run("davis346_sample"); }
TEST(GoldenVariants, EmlbDemo01) { run("davis346_emlb_demo01"); }
TEST(GoldenVariants, SyntheticSquare) { run("synthetic_square"); }

}  // namespace
}  // namespace edflow::ref
