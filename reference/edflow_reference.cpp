#include "reference/edflow_reference.h"

#include <stdexcept>

namespace edflow::ref {

EdflowReference::EdflowReference(const EdflowConfig& cfg, FindingSink sink)
    : log_(std::move(sink)), sfast_(with_shared_rotation(cfg.sfast, cfg.abmof), &log_), abmof_(cfg.abmof, &log_) {
  sfast_.set_config(cfg.sfast_register);
  abmof_.set_config(cfg.abmof_register);
}

EdflowRow EdflowReference::process(const Event& e) {
  EdflowRow row;
  row.index = next_index_++;
  log_.set_event(row.index, e.t_us);
  row.sfast = sfast_.process(e);
  row.abmof_ran = row.sfast.forwarded;
  if (row.abmof_ran) row.abmof = abmof_.process(e, row.sfast.corner);
  // With the loop closed in hardware both rotators follow the feedback k,
  // as they share the 700 as built; otherwise their rotations would drift.
  if (abmof_.feedback().closed_loop()) sfast_.set_area_threshold(abmof_.feedback().threshold());
  return row;
}

}  // namespace edflow::ref
