#include "power/reference_activity.h"

namespace edflow::power {

ReferenceActivity::ReferenceActivity(const memory::MultiscaleSliceMemory& mem, int sfast_ring)
    : ring_(sfast_ring) {
  for (size_t s = 0; s < mem.rams().size() && s < width_.abmof_scale.size(); ++s)
    if (!mem.rams()[s].sfast)
      width_.abmof_scale[s] = static_cast<double>(mem.rams()[s].primitives_per_access());
  if (const auto* r = mem.sfast_ram()) width_.sfast = static_cast<double>(r->primitives_per_access());
}

void ReferenceActivity::add(const ref::EdflowRow& row) {
  ++a_.events_in;
  const auto& sw = row.sfast.work;
  // rwSAE: ring reads and the event pixel's read-modify-write, one clear.
  a_.add("sfast.rw_sae", Action::BramRead, width_.sfast * (sw.ring_pixels_read + sw.words_written));
  a_.add("sfast.rw_sae", Action::BramWrite, width_.sfast * sw.words_written);
  a_.add("sfast.rw_sae", Action::BramClear, width_.sfast * sw.words_cleared);
  if (sw.checked) a_.add("sfast.streak_ranker", Action::Compare, ring_ * ring_);
  a_.add("aer", Action::AerHandshake, 1);  // one column word per event at least
  if (!row.abmof_ran) return;
  const auto& aw = row.abmof.work;
  for (size_t s = 0; s < aw.scale.size(); ++s) {
    const auto& w = aw.scale[s];
    const double prim = width_.abmof_scale[s];
    a_.add("abmof.rw_slices", Action::BramRead, prim * w.words_read);
    a_.add("abmof.rw_slices", Action::BramWrite, prim * w.words_written);
    a_.add("abmof.rw_slices", Action::BramClear, prim * w.words_cleared);
    a_.add("abmof.col_sad", Action::SadDsp, w.sad_ops_computed);
    a_.add("abmof.col_sad", Action::SadLut, w.sad_ops_computed);
  }
  if (aw.matched) ++a_.flow_vectors;
}

Activity ReferenceActivity::activity(double seconds) const {
  Activity a = a_;
  a.seconds = seconds;
  return a;
}

}  // namespace edflow::power
