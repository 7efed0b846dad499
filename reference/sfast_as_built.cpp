#include "reference/sfast_as_built.h"

namespace edflow::ref {

SfastConfig SfastConfig::thesis() {
  SfastConfig c;
  c.rotation = SliceRotatorConfig::thesis();
  c.rings = SfastRings::InnerAndOuter;
  c.clear = SliceClear::Full;
  return c;
}

SfastAsBuilt::SfastAsBuilt(const SfastConfig& cfg, FindingLog* log)
    : rings_(cfg.rings),
      threshold_(cfg.threshold),
      outer_min_(cfg.outer_min_streak),
      outer_max_(cfg.outer_max_streak),
      inner_min_(cfg.inner_min_streak),
      inner_max_(cfg.inner_max_streak),
      condition2_(cfg.condition2),
      doubled_(cfg.events_out_doubled),
      clear_(cfg.clear),
      internal_area_threshold_(cfg.rotation.area_threshold),
      pre_(cfg.rotation, cfg.border_cells, cfg.sensor_width, cfg.sensor_height),
      slice_(SliceGeometry::for_sensor(cfg.sensor_width, cfg.sensor_height)),
      log_(log) {
  require(cfg.outer_min_streak <= cfg.outer_max_streak, cfg.outer_min_streak.name(),
          "must not exceed sfast.outer_max_streak");
  require(cfg.inner_min_streak <= cfg.inner_max_streak, cfg.inner_min_streak.name(),
          "must not exceed sfast.inner_max_streak");
  status_.threshold = static_cast<uint32_t>(threshold_);
  status_.area_threshold = static_cast<uint32_t>(internal_area_threshold_);
}

SfastPreProcessed SfastAsBuilt::pre_process(const Event& e) {
  // Config bit 3: area threshold from bits 23:8. As built the register copy
  // is sticky: clearing the bit keeps the last external value.
  if (config_ & 8u) internal_area_threshold_ = static_cast<int>((config_ >> 8) & 0xffff);
  SfastPreProcessed p = pre_.process(e, internal_area_threshold_, log_);
  status_.events_in++;
  status_.area_threshold = static_cast<uint32_t>(internal_area_threshold_);
  return p;
}

RingValues SfastAsBuilt::rw_sae(const SfastPreProcessed& p, RingValues* inner, SfastWork* work) {
  slice_.accumulate(p.x, p.y, p.slot, log_);
  if (clear_ == SliceClear::Incremental) {
    slice_.clear_next_word(static_cast<uint8_t>(p.slot + 3));
    work->words_cleared = 1;
  } else if (p.rotated) {
    slice_.clear_slot(p.slot);
    work->words_cleared = static_cast<uint16_t>(slice_.words_per_slice());
  }
  uint8_t ref = static_cast<uint8_t>((p.slot + 1) & 3);
  RingValues outer = slice_.read_ring(p.x, p.y, ref, kOuterRing, log_);
  work->ring_pixels_read = kOuterRingSize;  // read even when the result is unused
  work->words_written = 1;
  if (rings_ == SfastRings::InnerAndOuter && inner) {
    *inner = slice_.read_ring(p.x, p.y, ref, kInnerRing, log_);
    work->ring_pixels_read += kInnerRingSize;
  }
  if (p.ts == 0) outer.size = 0;  // "size 0": nothing is ranked or checked
  return outer;
}

bool SfastAsBuilt::combine(bool corner, SfastResult* res) {
  bool flag = (config_ & 1u) ? true : corner;  // bit 0: fake-corner mode
  res->corner = flag;
  res->forwarded = !(config_ & 2u) || corner;  // bit 1: filter mode
  status_.events_out += doubled_ ? 2 : 1;
  if (doubled_) note(log_, Quirk::SfastEventsOutDoubled);
  if (corner) status_.corners++;  // counts the detector's flag, not the forced one
  return flag;
}

SfastResult SfastAsBuilt::process(const Event& e) {
  SfastResult res;
  apply_threshold_config();
  res.pre = pre_process(e);
  res.work.rotated = res.pre.rotated;
  RingValues inner;
  RingValues outer = rw_sae(res.pre, &inner, &res.work);
  res.work.checked = outer.size != 0;
  res.outer = check_idx(rank_ring(outer));
  combine(final_corner_checking(res.outer, inner, &res), &res);
  return res;
}

void SfastAsBuilt::apply_threshold_config() {
  if (config_ & 4u) threshold_ = static_cast<int>((config_ >> 8) & 0xff);
  status_.threshold = static_cast<uint32_t>(threshold_);
}

StreakResult SfastAsBuilt::check_idx(const RingRanks& outer) const {
  return detect_streak(outer, threshold_, outer_min_, outer_max_);
}

bool SfastAsBuilt::final_corner_checking(const StreakResult& outer, const RingValues& inner,
                                         SfastResult* res) const {
  bool corner = condition2_ ? condition2(outer, kOuterRing) : outer.corner;
  if (rings_ == SfastRings::InnerAndOuter && outer.corner) {
    res->inner_corner = detect_streak(rank_ring(inner), threshold_, inner_min_, inner_max_).corner;
    corner = corner && res->inner_corner;
  }
  return corner;
}

}  // namespace edflow::ref
