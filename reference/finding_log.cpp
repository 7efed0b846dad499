#include "reference/finding_log.h"

namespace edflow::ref {

namespace {
// The codes of the Quirks, in their order; place and message are the
// registry's entries (common/finding_registry.cpp).
constexpr std::array<const char*, static_cast<size_t>(Quirk::kCount)> kQuirkCodes{
    "sfast.ring_read_out_of_range",   "sfast.write_out_of_range",
    "sfast.events_out_doubled",       "abmof.slice_read_out_of_range",
    "abmof.write_out_of_range",       "abmof.area_out_of_range",
    "abmof.reorder_read_out_of_range", "abmof.valid_count_9bit_wrap",
    "abmof.zero_count_inner_loop",    "abmof.zero_count_changed_validity",
    "abmof.delta_ts_9bit_wrap",       "abmof.feedback_sum_16bit_wrap",
    "abmof.result_bits_unassigned",   "abmof.invalid_scale_seeds_next",
    "abmof.rotation_before_clear",    "abmof.rotation_stalled_for_clear",
};
}  // namespace

const FindingInfo& quirk_info(Quirk q) { return finding_info(kQuirkCodes[static_cast<size_t>(q)]); }

Finding FindingLog::make(Quirk q, const Slot& s) const {
  const FindingInfo& info = quirk_info(q);
  Finding f;
  f.code = info.code;
  f.place = info.place;
  f.message = info.summary;
  f.t_us = s.t_us;
  f.event_index = s.event_index;
  f.occurrences = s.count;
  return f;
}

std::vector<Finding> FindingLog::findings() const {
  std::vector<Finding> out;
  for (size_t i = 0; i < slots_.size(); ++i)
    if (slots_[i].count) out.push_back(make(static_cast<Quirk>(i), slots_[i]));
  return out;
}

}  // namespace edflow::ref
