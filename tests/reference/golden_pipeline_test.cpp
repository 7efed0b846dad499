// SFAST then ABMOF as built against the golden outputs of the HLS C models
// (../shared/golden/README.md): corner flag and 11-bit result word on every
// event, rotation and valid-vector counts, status registers at the end.
#include <gtest/gtest.h>

#include <sstream>

#include "reference/edflow_reference.h"
#include "tests/reference/golden_files.h"

namespace edflow::ref {
namespace {

struct Expected {
  const char* name;
  uint64_t events, corners, rotations, valid;
  SfastStatus sfast;
  AbmofStatus abmof;
};

std::string describe(size_t i, const Event& e, const SfastResult& s, const AbmofResult& a,
                     const test::GoldenRow& g) {
  std::ostringstream o;
  o << "event " << i << " (t=" << e.t_us << " x=" << e.x << " y=" << e.y << " p=" << int(e.p)
    << "): model corner=" << s.corner << " word=" << a.word << " (scale minima";
  for (int k = 2; k >= 0; --k)
    o << " s" << k << ":" << a.scale[k].min_sad << "/0x" << std::hex << int(a.scale[k].code)
      << std::dec;
  o << "), golden corner=" << g.sfast_corner << " word=" << g.abmof_word;
  return o.str();
}

void run(const Expected& x) {
  auto events = test::read_golden_events(x.name);
  auto rows = test::read_golden_rows(x.name);
  ASSERT_EQ(events.size(), x.events);
  ASSERT_EQ(rows.size(), x.events);
  FindingLog log;
  SfastAsBuilt sfast({}, &log);
  AbmofAsBuilt abmof({}, &log);
  uint64_t rotations = 0, valid = 0, bad = 0;
  double vx = 0, vy = 0;
  for (size_t i = 0; i < events.size(); ++i) {
    log.set_event(static_cast<int64_t>(i), events[i].t_us);
    SfastResult s = sfast.process(events[i]);
    AbmofResult a = abmof.process(events[i], s.corner);
    rotations += a.rotation;
    valid += a.valid;
    FlowVelocity v = flow_velocity(a);
    vx += v.vx_pps;
    vy += v.vy_pps;
    bool same = int(s.corner) == rows[i].sfast_corner && a.word == rows[i].abmof_word;
    if (!same && bad++ == 0) ADD_FAILURE() << x.name << ": first mismatch at " << describe(i, events[i], s, a, rows[i]);
  }
  EXPECT_EQ(bad, 0u) << x.name << ": events that differ";
  EXPECT_EQ(rotations, x.rotations);
  EXPECT_EQ(valid, x.valid);
  EXPECT_EQ(sfast.status().events_in, x.sfast.events_in);
  EXPECT_EQ(sfast.status().events_out, x.sfast.events_out);
  EXPECT_EQ(sfast.status().corners, x.sfast.corners);
  AbmofStatus st = abmof.status();
  EXPECT_EQ(st.delta_ts, x.abmof.delta_ts);
  EXPECT_EQ(st.area_threshold, x.abmof.area_threshold);
  EXPECT_EQ(st.feedback_threshold, x.abmof.feedback_threshold);
  EXPECT_EQ(st.vector_count, x.abmof.vector_count);
  EXPECT_EQ(st.radius_sum, x.abmof.radius_sum);
  EXPECT_EQ(st.average_target, x.abmof.average_target);
  std::cout << "  mean flow of the valid vectors: (" << vx / double(valid ? valid : 1) << ", "
            << vy / double(valid ? valid : 1) << ") px/s\n";
  for (const Finding& f : log.findings())
    std::cout << "  finding " << f.code << " first at event " << f.event_index << " (t=" << f.t_us
              << " us), " << f.occurrences << " times\n";
}

TEST(GoldenPipeline, DavisSample) {
  run({"davis346_sample", 6676, 1050, 2, 221, {6676, 13352, 1050, 3, 700}, {136, 700, 700, 0, 0, 30}});
}
TEST(GoldenPipeline, EmlbDemo01) {
  run({"davis346_emlb_demo01", 319512, 50736, 29, 46029, {319512, 639024, 50736, 3, 700},
       {23, 700, 1641, 1528, 49187, 30}});
}
TEST(GoldenPipeline, SyntheticSquareFlowIsTheMotion) {
  // The square moves at (+100, +50) px/s; the as-built vectors are (-4, -2)
  // over the slice interval, so the velocity must come out near the motion.
  auto events = test::read_golden_events("synthetic_square");
  EdflowReference ref;
  double vx = 0, vy = 0;
  int n = 0;
  for (const Event& e : events) {
    FlowVelocity v = flow_velocity(ref.process(e).abmof);
    if (!v.valid) continue;
    vx += v.vx_pps, vy += v.vy_pps, ++n;
  }
  ASSERT_GT(n, 1000);
  EXPECT_NEAR(vx / n, 100.0, 10.0);
  EXPECT_NEAR(vy / n, 50.0, 5.0);
}

TEST(GoldenPipeline, SyntheticSquare) {
  run({"synthetic_square", 100000, 4999, 11, 4426, {100000, 200000, 4999, 3, 700},
       {67, 700, 1102, 346, 6920, 30}});
}

}  // namespace
}  // namespace edflow::ref

namespace edflow::ref {
namespace {

// The contract the timed PE models rely on: driving ABMOF stage by stage,
// with the rotator one event ahead of the rest (as a pipeline does), gives
// the same words as process().
TEST(GoldenPipeline, StageApiInPipelineOrderEqualsProcess) {
  auto events = test::read_golden_events("davis346_sample");
  auto rows = test::read_golden_rows("davis346_sample");
  AbmofAsBuilt a;
  SliceStep pending{};
  size_t bad = 0;
  auto finish = [&](size_t k, SliceStep step) {
    const Event& e = events[k];
    bool matched = rows[k].sfast_corner != 0;
    AbmofResult res;
    std::array<ScaleMatch, 3> m{};
    std::array<InitOffset, 3> init{};
    InitOffset next{};
    for (int s = 2; s >= 0; --s) {
      a.rw_slices(s, e, step.slot, matched, &res.work.scale[s]);
      if (!matched) continue;
      init[s] = next;
      m[s] = a.matcher(s).match(a.read_patch(s, e, step.slot, next), nullptr, nullptr);
      if (s > 0) next = get_init_offset_for_next_scale(m[s], next, nullptr);
    }
    FlowDecision d = matched ? a.decide(e, m, init) : FlowDecision{};
    bad += a.feedback_and_output(d, step.rotated, &res) != rows[k].abmof_word;
  };
  for (size_t k = 0; k < events.size(); ++k) {
    SliceStep step = a.rotate_slice(events[k]);
    if (k > 0) finish(k - 1, pending);
    pending = step;
  }
  finish(events.size() - 1, pending);
  EXPECT_EQ(bad, 0u);
}

}  // namespace
}  // namespace edflow::ref
