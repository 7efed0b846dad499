#include "reference/finding_log.h"

namespace edflow::ref {

namespace {
constexpr std::array<QuirkInfo, static_cast<size_t>(Quirk::kCount)> kQuirks{{
    {"sfast.ring_read_out_of_range", "edflow.sfast.rw_sae",
     "SFAST reads ring pixels outside its slice copy (coordinates wrap in 10 bits) for an event "
     "near the border; the C model reads out of bounds, the result is discarded"},
    {"sfast.write_out_of_range", "edflow.sfast.rw_sae",
     "an event address lies outside SFAST's slice memory (512x512 as built); the C model writes out of bounds"},
    {"sfast.events_out_doubled", "edflow.sfast.combine_output",
     "SFAST's events-out status counter (0x24) adds 2 per event"},
    {"abmof.slice_read_out_of_range", "edflow.abmof.rw_slices",
     "ABMOF reads a block pixel outside its slice arrays (10-bit index wrap near the border); the "
     "C model reads out of bounds, the scale is flagged invalid"},
    {"abmof.write_out_of_range", "edflow.abmof.rw_slices",
     "an event address lies outside ABMOF's slice arrays; the C model writes out of bounds"},
    {"abmof.area_out_of_range", "edflow.abmof.rotate_slice",
     "an event address lies outside the 32x32 area counters; the C model indexes out of bounds"},
    {"abmof.reorder_read_out_of_range", "edflow.abmof.reorder_scale0",
     "reOrderStreamScale0 reads tagBlockCol[31..32] (NPC padding past the 31 columns) at search "
     "offsets 5 and 6; the columns are masked later"},
    {"abmof.valid_count_9bit_wrap", "edflow.abmof.accumulate",
     "a block's 9-bit valid-pixel count wrapped (a 25x25 block can hold 625 non-zero pixels)"},
    {"abmof.zero_count_inner_loop", "edflow.abmof.accumulate",
     "scales 0 and 1 add the reference block's non-zero count once per y offset (7 times)"},
    {"abmof.zero_count_changed_validity", "edflow.abmof.accumulate",
     "the 7-fold reference non-zero count made a block valid that the intended count rejects"},
    {"abmof.delta_ts_9bit_wrap", "edflow.abmof.rotate_slice",
     "the last-rotation delta-ts status (0x18, (t - t_last) >> 9) overflowed its 9 bits"},
    {"abmof.feedback_sum_16bit_wrap", "edflow.abmof.feedback",
     "the feedback vector count or radius sum (0x30/0x38) wrapped at 16 bits"},
    {"abmof.result_bits_unassigned", "edflow.abmof.feedback",
     "bits 16..11 of ABMOF's 17-bit result word are never assigned (undefined on the bus)"},
    {"abmof.invalid_scale_seeds_next", "edflow.abmof.init_offset",
     "a scale whose blocks were all rejected (offset code 0x3f) still seeds the next scale with "
     "an initial offset of +8 px"},
    {"abmof.rotation_before_clear", "edflow.abmof.rw_slices",
     "with the background clear state machine (§6.4.1) a slice rotation came before the spare "
     "slice was cleared: the new slice t starts with dirty words (stale counts)"},
    {"abmof.rotation_stalled_for_clear", "edflow.abmof.rw_slices",
     "with the background clear state machine (§6.4.1) a slice rotation came before the spare "
     "slice was cleared and waited for the clear (RWSlices stalled)"},
}};
}  // namespace

const QuirkInfo& quirk_info(Quirk q) { return kQuirks[static_cast<size_t>(q)]; }

Finding FindingLog::make(Quirk q, const Slot& s) const {
  const QuirkInfo& info = quirk_info(q);
  Finding f;
  f.code = info.code;
  f.place = info.place;
  f.message = info.message;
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
