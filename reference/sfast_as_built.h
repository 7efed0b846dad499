// SFAST corner detector as built (HLS: SFAST_process_data, sfast.cpp), stage
// by stage: preProcessStream (own slice rotation, border marking) -> rwSAE
// (write, incremental clear, ring read from slice t+1) -> sortedIdx
// (rank_ring) -> checkIdx (detect_streak) -> finalCornerChecking
// (condition2) -> combineOutputStream (flag, status counters).
// The thesis variant (inner then outer ring, §6.3.2) is a parameter.
#pragma once
#include <cstdint>

#include "common/event.h"
#include "reference/finding_log.h"
#include "common/param.h"
#include "reference/multiscale_slices.h"
#include "reference/sfast_condition2.h"
#include "reference/sfast_pre_process.h"
#include "reference/sfast_slice.h"

namespace edflow::ref {

enum class SfastRings : uint8_t { OuterOnly, InnerAndOuter };
}  // namespace edflow::ref
template <>
struct edflow::EnumNames<edflow::ref::SfastRings> {
  static constexpr std::array<const char*, 2> names{"OuterOnly", "InnerAndOuter"};
};
namespace edflow::ref {


struct SfastConfig {
  // SFAST's own copy of the area logic; in a camera it follows ABMOF's
  // rotation.* (with_shared_rotation, edflow_reference.h), so the tree
  // binds it once and visit() leaves it out.
  SliceRotatorConfig rotation;
  Param<SfastRings> rings{SfastRings::OuterOnly, "sfast.rings",
                          "circles tested: OuterOnly (as built; the inner ring is dead code) or "
                          "InnerAndOuter (thesis: a corner on both)",
                          SfastRings::OuterOnly, SfastRings::InnerAndOuter, Unit::none, Hw::estimated};
  Param<int> threshold{3, "sfast.threshold",
                       "KP_thr: min streak count minus max other count must exceed it", 0, 255};
  Param<int> outer_min_streak{3, "sfast.outer_min_streak", "shortest outer streak tested", 1, 11, Unit::pixels, Hw::unmodelled};
  Param<int> outer_max_streak{11, "sfast.outer_max_streak", "longest outer streak tested", 1, 11, Unit::pixels, Hw::unmodelled};
  Param<int> inner_min_streak{3, "sfast.inner_min_streak", "shortest inner streak tested", 1, 7, Unit::pixels, Hw::unmodelled};
  Param<int> inner_max_streak{6, "sfast.inner_max_streak",
                              "longest inner streak tested (HLS INNER_STREAK_SIZE_END 6)", 1, 7, Unit::pixels, Hw::unmodelled};
  Param<bool> condition2{true, "sfast.condition2", "apply the Condition 2 shape check", false,
                         true, Unit::none, Hw::unmodelled};
  Param<int> border_cells{4, "sfast.border_cells",
                          "coarse pixels at each sensor edge whose events are never checked", 0,
                          30};
  Param<int> sensor_width{346, "sfast.sensor_width",
                          "pixels along x: the border rule, and the slice copy and address width "
                          "the IP is built with (slice_geometry.h: 346 -> 512, as built)",
                          16, 4096, Unit::pixels, Hw::estimated};
  Param<int> sensor_height{260, "sfast.sensor_height",
                           "pixels along y: the border rule and the slice copy (260 -> 512)", 16,
                           4096, Unit::pixels, Hw::estimated};
  Param<SliceClear> clear{SliceClear::Incremental, "sfast.clear",
                          "spare-slice clearing: Incremental (as built, one word per event) or "
                          "Full (the slice is empty when written)",
                          SliceClear::Incremental, SliceClear::Full, Unit::none, Hw::unmodelled};
  Param<bool> events_out_doubled{true, "sfast.events_out_doubled",
                                 "count 2 per event in the events-out status (as built)", false,
                                 true};

  template <class F>
  void visit(F&& f) const {
    f(rings), f(threshold), f(outer_min_streak), f(outer_max_streak), f(inner_min_streak),
        f(inner_max_streak), f(condition2), f(border_cells), f(sensor_width), f(sensor_height),
        f(clear), f(events_out_doubled);
  }
  static SfastConfig thesis();
};

// Work of one event, for the timing and power models.
struct SfastWork {
  uint8_t ring_pixels_read = 0;  // BRAM reads of ring pixels (one word each)
  uint8_t words_written = 0;     // read-modify-write of the event pixel
  uint16_t words_cleared = 0;    // background clear of the spare slice (512 at a full clear)
  bool checked = false;          // ranking and streak test ran (size != 0)
  bool rotated = false;          // preProcessStream ran its 32-step reset loop
};

struct SfastResult {
  bool corner = false;     // final flag (config bit 0 forces it)
  bool forwarded = true;   // false in filter mode (config bit 1) for a non-corner
  SfastPreProcessed pre;
  StreakResult outer;      // checkIdx result (size, start) on the outer ring
  bool inner_corner = true;
  SfastWork work;
};

// The status values of the AXI4-Lite slave (offsets, reset values:
// platforms/davis346zynq/edflow/sfast_register_desc.cpp), as the IP's
// state gives them.
struct SfastStatus {
  uint64_t events_in = 0;
  uint64_t events_out = 0;
  uint64_t corners = 0;
  uint32_t threshold = 0;       // set from the configuration at construction
  uint32_t area_threshold = 0;  // idem; then the k in use, at every event (preProcessStream)

  // Each value by its name in the register description.
  template <class F>
  void visit(F&& f) const {
    f("events_in", events_in), f("events_out", events_out), f("corners", corners),
        f("threshold", threshold), f("area_threshold", area_threshold);
  }
};

class SfastAsBuilt {
 public:
  explicit SfastAsBuilt(const SfastConfig& cfg = {}, FindingLog* log = nullptr);

  // Config register 0x10: bit 0 every event a corner, bit 1 only corners
  // pass, bit 2 threshold from bits 15:8, bit 3 area threshold from 23:8.
  void set_config(uint32_t reg) { config_ = reg; }
  // The area threshold k from outside (the firmware, or ABMOF's feedback
  // when the loop is closed in hardware), so both IPs rotate together.
  void set_area_threshold(int k) { internal_area_threshold_ = k; }

  SfastResult process(const Event& e);

  // Stages, for the timed PE models (each mutates state as the PE does).
  SfastPreProcessed pre_process(const Event& e);
  RingValues rw_sae(const SfastPreProcessed& p, RingValues* inner, SfastWork* work);
  // Config bit 2: the threshold from bits 15:8 (sticky, as built).
  void apply_threshold_config();
  // checkIdx with this IP's threshold (config bit 2) and streak range.
  StreakResult check_idx(const RingRanks& outer) const;
  // finalCornerChecking (if enabled) and, with both rings, the inner test.
  bool final_corner_checking(const StreakResult& outer, const RingValues& inner,
                             SfastResult* res) const;
  bool combine(bool corner, SfastResult* res);
  int threshold() const { return threshold_; }

  const SfastStatus& status() const { return status_; }
  const SliceRotator& rotator() const { return pre_.rotator(); }
  const SfastSlice& slice() const { return slice_; }

 private:
  SfastRings rings_;
  int threshold_, outer_min_, outer_max_, inner_min_, inner_max_;
  bool condition2_;
  bool doubled_;
  SliceClear clear_;
  int internal_area_threshold_;
  uint32_t config_ = 0;
  SfastPreProcess pre_;
  SfastSlice slice_;
  SfastStatus status_;
  FindingLog* log_;
};

}  // namespace edflow::ref
