// What the work trace keeps of an EDFLOW token (work_trace.h IpWork): the
// fields the IP's cost formulas and decisions read, as the output packer
// finds them when the event leaves the IP.
#pragma once
#include "models/pe/edflow_token.h"
#include "retime/work_trace.h"

namespace edflow::retime {

inline IpWork ip_work(const pe::EdflowToken& t) {
  IpWork w;
  w.written = t.ip_written;
  w.pre_rotated = t.sfast.pre.rotated;
  w.rotated = t.step.rotated;
  // finalCornerChecking's flag is the final one unless SFAST's config bit 0
  // forces corners, which a recording refuses (work_recording.cpp).
  w.corner_checked = t.corner;
  w.corner = t.corner;
  w.matched = t.matched;
  w.skipped = t.skipped;
  w.ring = t.outer.size;
  for (size_t s = 0; s < w.clears.size(); ++s) w.clears[s] = t.result.work.scale[s].words_cleared;
  return w;
}

}  // namespace edflow::retime
