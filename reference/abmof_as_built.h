// ABMOF as built (HLS: EVABMOFStreamWithControl, abmofAccel.cpp), stage by
// stage: truncateStreamWithControl (select = SFAST's corner flag) ->
// rotateSliceAllScales (SliceRotator) -> per scale, coarse (2, or
// abmof.scales - 1) to fine (0): rwSlices (MultiscaleSlices: write, clear,
// read RB/SA), [reOrderStream],
// colStreamToColSum + accumulateStream + findStreamMin (ScaleMatcher), then
// getInitOffsetForNextScale -> feedbackAndCombineOutputStream
// (check_and_combine, FeedbackControl, encode_result_word).
// Non-corner events skip the matching PEs but are still accumulated.
#pragma once
#include <array>
#include <cstdint>

#include "common/event.h"
#include "common/param_array.h"
#include "reference/density_check.h"
#include "reference/feedback_control.h"
#include "reference/multiscale_slices.h"
#include "reference/output_word.h"
#include "reference/scale_matcher.h"
#include "reference/slice_rotator.h"

namespace edflow::ref {

struct BlockMatchConfig {
  ParamArray<int, MultiscaleSlices::kScales> block{
      {25, 13, 7}, "match.block", "b per scale, fine (0) to coarse (2): block side (odd)", 3, 31,
      Unit::pixels, Hw::estimated, {"match.block_fine", "match.block_medium", "match.block_coarse"}};
  // NPC: the columns reOrderStream hands ColSad per step at each scale, so
  // both the HLS unroll (ColSad/RowSummer cycles and SAD units) and the
  // column groups of the inner-loop quirk (RowSummerConfig::npc).
  ParamArray<int, MultiscaleSlices::kScales> npc{
      {3, 1, 1}, "match.npc", "NPC per scale, fine (0) to coarse (2): ColSad columns per step", 1, 31,
      Unit::none, Hw::estimated, {"match.npc_fine", "abmof.timing.npc_medium", "abmof.timing.npc_coarse"}};

  Param<double> min_valid_fraction{
      0.01, "match.min_valid_fraction",
      "B_sparsity,max / SAD_overlap,min: a block with fewer than floor(f b^2) non-zero RB, TB "
      "or overlapping pixels is rejected (as built 0.01, thesis 0.10)",
      0.0, 1.0, Unit::fraction};
  Param<double> sad_limit_fraction{
      1.0, "match.sad_limit_fraction",
      "SAD_max: a minimum SAD >= f * 15 * b^2 is rejected (as built 1.0, from jAER's 2 x 0.5; "
      "thesis 0.5)",
      0.0, 1.0, Unit::fraction};
  Param<bool> zero_count_in_inner_loop{true, "match.zero_count_in_inner_loop",
                                       "scales 0/1 add the RB non-zero count 7 times (as built)",
                                       false, true};
  Param<bool> valid_count_9bit{true, "match.valid_count_9bit",
                               "TB/overlap pixel counts are 9 bits wide (as built)", false, true, Unit::none, Hw::estimated};
  Param<bool> dense{false, "match.dense", "match at every event, not only at corners", false,
                    true};

  template <class F>
  void visit(F&& f) const {
    f(block), f(npc), f(min_valid_fraction), f(sad_limit_fraction), f(zero_count_in_inner_loop),
        f(valid_count_9bit), f(dense);
  }
  static BlockMatchConfig thesis();
};

struct AbmofConfig {
  SliceRotatorConfig rotation = as_built_rotation();
  BlockMatchConfig match;
  FeedbackConfig feedback;
  Param<SlicePolarity> polarity{SlicePolarity::Ignore, "abmof.polarity",
                                "Ignore (as built: every event +1) or Signed (thesis option: ON "
                                "+1, OFF -1, signed 4-bit counts)",
                                SlicePolarity::Ignore, SlicePolarity::Signed, Unit::none, Hw::unmodelled};
  Param<SliceClear> clear{SliceClear::Incremental, "abmof.clear",
                          "spare-slice clearing: Incremental (as built, 2 words per event and "
                          "scale) or Full (thesis: the slice is empty when written)",
                          SliceClear::Incremental, SliceClear::Full, Unit::none, Hw::unmodelled};
  Param<int> sensor_width{346, "abmof.sensor_width",
                          "pixels along x: the density check's border, and the slice memory and "
                          "address width the IP is built with (slice_geometry.h: 346 -> 512 "
                          "columns, as built)",
                          16, 4096, Unit::pixels, Hw::estimated};
  Param<int> sensor_height{260, "abmof.sensor_height",
                           "pixels along y: border and slice memory (260 -> 512 rows, as built)",
                           16, 4096, Unit::pixels, Hw::estimated};
  // §3.2.4, §6.4.3: coarse to fine, each coarser scale seeding the next
  // finer one's initial offset. The HLS IP is built for 3; with n < 3 the
  // search starts at scale n-1 with a zero initial offset and the scales
  // n..2 (their slice RAMs and matching PEs) do not exist. The area grid
  // counts scale-0 pixels, so the rotations do not depend on n.
  Param<int> scales{3, "abmof.scales",
                    "ABMOF scales, coarse (n-1) to fine (0): 3 as built; 1 and 2 are what-ifs of "
                    "the thesis's multi-scale design (§3.2.4, §6.4.3)",
                    1, MultiscaleSlices::kScales, Unit::none, Hw::estimated};
  template <class F>
  void visit(F&& f) const {
    rotation.visit(f);
    match.visit(f);
    feedback.visit(f);
    f(polarity), f(clear), f(sensor_width), f(sensor_height), f(scales);
  }
  static SliceRotatorConfig as_built_rotation();  // ABMOF compares t in uint32
  static AbmofConfig thesis();
};

// What SliceRotator hands on with an event.
struct SliceStep {
  bool rotated = false;
  uint8_t slot = 0;  // write slot t for this event
  uint32_t full_clear_words = 0;  // SliceClear::Full: words cleared at this rotation
};

struct AbmofWork {
  bool matched = false;   // the matching PEs ran (corner, or dense mode)
  bool rotated = false;   // the 32x32 area reset loop ran
  std::array<ScaleWork, 3> scale{};
};

struct AbmofResult {
  uint16_t word = kWordNoFlow;  // bits 10..0 of the result word
  bool rotation = false;
  bool valid = false;
  int ofx = 0, ofy = 0;
  std::array<ScaleMatch, 3> scale{};  // per-scale minima (when matched)
  std::array<InitOffset, 3> init{};   // per-scale initial offsets
  // Time from the target slice (t-2) to the reference slice (t-1), each
  // slice's time being the mean of its first and last event: the interval
  // the vector spans. Velocity in px/s = -(ofx, ofy) * 1e6 / slice_interval_us.
  double slice_interval_us = 0;
  AbmofWork work;
};

// Flow velocity in px/s of a valid result (the vector points back in time).
struct FlowVelocity {
  double vx_pps = 0, vy_pps = 0;
  bool valid = false;
};
FlowVelocity flow_velocity(const AbmofResult& r);

// The status values of the AXI4-Lite slave (offsets, reset values:
// platforms/davis346zynq/edflow/abmof_register_desc.cpp), as the IP's
// state gives them (status()).
struct AbmofStatus {
  uint32_t delta_ts = 0;  // last rotation's delta-ts >> 9
  uint32_t area_threshold = 0;
  uint32_t feedback_threshold = 0;
  uint32_t vector_count = 0;
  uint32_t radius_sum = 0;
  uint32_t average_target = 0;

  // Each value by its name in the register description.
  template <class F>
  void visit(F&& f) const {
    f("delta_ts", delta_ts), f("area_threshold", area_threshold),
        f("feedback_threshold", feedback_threshold), f("vector_count", vector_count),
        f("radius_sum", radius_sum), f("average_target", average_target);
  }
};

class AbmofAsBuilt {
 public:
  explicit AbmofAsBuilt(const AbmofConfig& cfg = {}, FindingLog* log = nullptr);

  // Config register 0x10: bit 0 area threshold from bits 23:8, bit 1
  // average target from bits 23:8 (both sticky, as built).
  void set_config(uint32_t reg) { config_ = reg; }

  AbmofResult process(const Event& e, bool corner);

  // Stages, for the timed PE models. As in the hardware (idxStream), the
  // write slot travels with the event: a pipelined model may rotate for
  // event k+1 before event k reaches rwSlices. rw_slices must be called in
  // event order per scale (its clears precede the next event's write).
  SliceStep rotate_slice(const Event& e);
  // A cache hint for what rw_slices and read_patch will touch of the event
  // at every scale (MultiscaleSlices::prefetch_*); changes nothing.
  void prefetch(const Event& e, uint8_t slot, bool matched) const;
  // rwSlices<s>: write + background clear for one scale.
  void rw_slices(int scale, const Event& e, uint8_t slot, bool matched, ScaleWork* work);
  // The timed model's clear state machine (abmof.slice_clear=background)
  // empties the spare slices: from now on rotate_slice and rw_slices clear
  // nothing, and clear_slice_words applies what the state machine cleared.
  void set_external_clear() { external_clear_ = true; }
  void clear_slice_words(int scale, uint8_t slot, int64_t words) {
    slices_.clear_first_words(scale, slot, words);
  }
  // rwSlices<s> reads: RB from slot+1 and SA from slot+2, as a copy.
  MatchPatch read_patch(int scale, const Event& e, uint8_t slot, InitOffset init) const;
  // The same into `into`: a fresh MatchPatch or one read_patch filled before
  // (MultiscaleSlices::read_patch).
  void read_patch(int scale, const Event& e, uint8_t slot, InitOffset init, MatchPatch& into) const;
  // Mean time of slice slot+1 minus that of slot+2 (see AbmofResult).
  double slice_interval_us(uint8_t slot) const;
  const ScaleMatcher& matcher(int scale) const { return matchers_[static_cast<size_t>(scale)]; }
  // abmof.scales: the scales 0 .. scales() - 1 exist; the search starts at
  // scales() - 1 (scale entries above it stay empty in every result).
  int scales() const { return slices_.scales(); }
  FlowDecision decide(const Event& e, const std::array<ScaleMatch, 3>& m,
                      const std::array<InitOffset, 3>& init) const;
  // What decide() checks against: blocks, SAD limits (from
  // match.sad_limit_fraction), scales and the sensor's border.
  const DensityCheckConfig& density_check() const { return check_; }
  uint16_t feedback_and_output(const FlowDecision& d, bool rotation, AbmofResult* res);

  AbmofStatus status() const;
  const SliceRotator& rotator() const { return rotator_; }
  const MultiscaleSlices& slices() const { return slices_; }
  const FeedbackControl& feedback() const { return feedback_; }

 private:
  bool dense_;
  SliceClear clear_;
  bool external_clear_ = false;
  std::array<int, 3> block_{};
  DensityCheckConfig check_;
  std::array<ScaleMatcher, 3> matchers_;
  int internal_area_threshold_;
  uint32_t config_ = 0;
  SliceRotator rotator_;
  MultiscaleSlices slices_;
  FeedbackControl feedback_;
  FindingLog* log_;
  // process(): one patch per scale, refilled at every match (same block, so
  // read_patch never has columns of a larger block to zero).
  std::array<MatchPatch, 3> patch_{};
};

}  // namespace edflow::ref
