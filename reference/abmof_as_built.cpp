#include "reference/abmof_as_built.h"

namespace edflow::ref {

namespace {
RowSummerConfig summer_config(const BlockMatchConfig& m, int scale) {
  const int block = m.block[scale];
  RowSummerConfig c;
  c.block = block;
  // int(0.01f * b^2) as built: 6, 1, 0 at scales 0, 1, 2.
  c.min_valid = static_cast<int>(m.min_valid_fraction * block * block + 1e-9);
  // Scales 0 and 1 share the inner-loop quirk; scale 2 is coded differently.
  c.zero_count_in_inner_loop = m.zero_count_in_inner_loop && scale < 2;
  c.npc = m.npc[scale];
  c.valid_count_9bit = m.valid_count_9bit;
  return c;
}
}  // namespace

BlockMatchConfig BlockMatchConfig::thesis() {
  BlockMatchConfig c;
  c.min_valid_fraction = 0.10;
  c.sad_limit_fraction = 0.5;
  c.zero_count_in_inner_loop = false;
  c.valid_count_9bit = false;
  return c;
}

SliceRotatorConfig AbmofConfig::as_built_rotation() {
  SliceRotatorConfig r;
  r.unsigned_time_compare = true;
  return r;
}

AbmofConfig AbmofConfig::thesis() {
  AbmofConfig c;
  c.clear = SliceClear::Full;
  c.rotation = SliceRotatorConfig::thesis();
  c.match = BlockMatchConfig::thesis();
  c.feedback = FeedbackConfig::thesis();
  return c;
}

AbmofAsBuilt::AbmofAsBuilt(const AbmofConfig& cfg, FindingLog* log)
    : dense_(cfg.match.dense),
      clear_(cfg.clear),
      block_{cfg.match.block.get()},
      matchers_{ScaleMatcher(summer_config(cfg.match, 0)), ScaleMatcher(summer_config(cfg.match, 1)),
                ScaleMatcher(summer_config(cfg.match, 2))},
      internal_area_threshold_(cfg.rotation.area_threshold),
      rotator_(cfg.rotation, SliceGeometry::for_sensor(cfg.sensor_width, cfg.sensor_height)),
      slices_(cfg.polarity, SliceGeometry::for_sensor(cfg.sensor_width, cfg.sensor_height),
              cfg.scales),
      feedback_(cfg.feedback),
      log_(log) {
  for (int s = 0; s < 3; ++s) {
    require(block_[s] % 2 == 1, "match.block", "block sides must be odd");
    check_.block[s] = block_[s];
    // ap_uint<4>(15) * 2 * area * maxAllowedSadDistance(0.5), as built.
    check_.sad_limit[s] =
        static_cast<int>(15.0 * block_[s] * block_[s] * cfg.match.sad_limit_fraction + 1e-9);
  }
  check_.scales = cfg.scales;
  check_.sensor_width = cfg.sensor_width;
  check_.sensor_height = cfg.sensor_height;
}

SliceStep AbmofAsBuilt::rotate_slice(const Event& e) {
  if (config_ & 1u) internal_area_threshold_ = static_cast<int>((config_ >> 8) & 0xffff);
  int k = feedback_.closed_loop() ? feedback_.threshold() : internal_area_threshold_;
  rotator_.set_area_threshold(k);
  SliceStep step;
  const uint32_t mask = slices_.geometry().address_mask();
  step.rotated = rotator_.on_event(e.x & mask, e.y & mask, e.t_us, log_);
  step.slot = rotator_.write_slot();
  if (step.rotated && clear_ == SliceClear::Full && !external_clear_) {
    // The thesis clears the spare slice in the background during the last
    // slice; modelled as one clear of the new slice t at the rotation. Safe
    // in a pipeline: events still in flight neither write nor read it.
    for (int s = 0; s < slices_.scales(); ++s) {
      slices_.clear_slot(s, step.slot);
      step.full_clear_words += static_cast<uint32_t>(slices_.geometry().words(s));
    }
  }
  return step;
}

void AbmofAsBuilt::prefetch(const Event& e, uint8_t slot, bool matched) const {
  for (int s = 0; s < slices_.scales(); ++s) {
    slices_.prefetch_pixel(s, slot, e.x, e.y);
    if (matched)
      slices_.prefetch_block(s, static_cast<uint8_t>(slot + 1), e.x, e.y, block_[static_cast<size_t>(s)]);
  }
}

void AbmofAsBuilt::rw_slices(int scale, const Event& e, uint8_t slot, bool matched,
                             ScaleWork* work) {
  slices_.accumulate(scale, slot, e.x, e.y, e.p != 0, log_);
  const int columns = block_[static_cast<size_t>(scale)] + 2 * MatchPatch::kRadius;
  // Two words per pipeline step: one step without matching, b + 2r with it.
  int cleared = 0;  // SliceClear::Full: done at the rotation (rotate_slice)
  if (clear_ == SliceClear::Incremental && !external_clear_) {
    cleared = matched ? 2 * columns : 2;
    slices_.clear_next_words(scale, static_cast<uint8_t>(slot + 3), cleared);
  }
  work->words_written = 1;
  work->words_cleared = static_cast<uint16_t>(cleared);
  work->words_read = static_cast<uint16_t>(1 + (matched ? 4 * columns : 0));
  work->columns = static_cast<uint16_t>(matched ? columns : 0);
}

MatchPatch AbmofAsBuilt::read_patch(int scale, const Event& e, uint8_t slot,
                                    InitOffset init) const {
  MatchPatch p;
  read_patch(scale, e, slot, init, p);
  return p;
}

void AbmofAsBuilt::read_patch(int scale, const Event& e, uint8_t slot, InitOffset init,
                              MatchPatch& into) const {
  slices_.read_patch(scale, static_cast<uint8_t>(slot + 1), static_cast<uint8_t>(slot + 2), e.x, e.y,
                     init, block_[static_cast<size_t>(scale)], log_, into);
}

FlowDecision AbmofAsBuilt::decide(const Event& e, const std::array<ScaleMatch, 3>& m,
                                  const std::array<InitOffset, 3>& init) const {
  return check_and_combine(check_, e.x, e.y, m, init);
}

uint16_t AbmofAsBuilt::feedback_and_output(const FlowDecision& d, bool rotation,
                                           AbmofResult* res) {
  if (config_ & 2u) feedback_.set_target(static_cast<int>((config_ >> 8) & 0xffff));
  feedback_.update(d.valid, d.ofx, d.ofy, rotation, log_);
  note(log_, Quirk::AbmofResultBitsUnassigned);
  res->rotation = rotation;
  res->valid = d.valid && !rotation;
  res->ofx = res->valid ? d.ofx : 0;
  res->ofy = res->valid ? d.ofy : 0;
  res->word = encode_result_word(rotation, d.valid, d.ofx, d.ofy);
  return res->word;
}

AbmofResult AbmofAsBuilt::process(const Event& e, bool corner) {
  AbmofResult res;
  const SliceStep step = rotate_slice(e);
  const bool rotation = step.rotated;
  bool matched = dense_ || corner;
  res.work.rotated = rotation;
  res.work.matched = matched;
  InitOffset init{};  // the coarsest scale searches around the event itself
  for (int s = scales() - 1; s >= 0; --s) {
    auto& work = res.work.scale[static_cast<size_t>(s)];
    rw_slices(s, e, step.slot, matched, &work);
    if (!matched) continue;
    res.init[static_cast<size_t>(s)] = init;
    MatchPatch& patch = patch_[static_cast<size_t>(s)];  // refilled in place, no 2.8 kB reset
    read_patch(s, e, step.slot, init, patch);
    res.scale[static_cast<size_t>(s)] = matchers_[static_cast<size_t>(s)].match(patch, log_, &work);
    if (s > 0) init = get_init_offset_for_next_scale(res.scale[static_cast<size_t>(s)], init, log_);
  }
  FlowDecision d = matched ? decide(e, res.scale, res.init) : FlowDecision{};
  res.slice_interval_us = slice_interval_us(step.slot);
  feedback_and_output(d, rotation, &res);
  return res;
}

double AbmofAsBuilt::slice_interval_us(uint8_t slot) const {
  return rotator_.slice_time_us(static_cast<uint8_t>(slot + 1)) -
         rotator_.slice_time_us(static_cast<uint8_t>(slot + 2));
}

FlowVelocity flow_velocity(const AbmofResult& r) {
  FlowVelocity v;
  if (!r.valid || r.slice_interval_us <= 0) return v;
  v.valid = true;
  v.vx_pps = -r.ofx * 1e6 / r.slice_interval_us;
  v.vy_pps = -r.ofy * 1e6 / r.slice_interval_us;
  return v;
}

AbmofStatus AbmofAsBuilt::status() const {
  AbmofStatus s;
  s.delta_ts = rotator_.delta_ts_status();
  s.area_threshold = static_cast<uint32_t>(internal_area_threshold_);
  s.feedback_threshold = static_cast<uint32_t>(feedback_.threshold());
  s.vector_count = feedback_.vector_count();
  s.radius_sum = feedback_.radius_sum();
  s.average_target = static_cast<uint32_t>(feedback_.target());
  return s;
}

}  // namespace edflow::ref
