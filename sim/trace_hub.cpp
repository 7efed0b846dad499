#include "sim/trace_hub.h"

#include <algorithm>

namespace edflow::sim {

TraceHub& TraceHub::instance() {
  static TraceHub h;
  return h;
}

void TraceHub::add(TraceSink* s) {
  sinks_.push_back(s);
  on_ = true;
  for (auto* f : FifoBase::all()) f->observe(this);
}

void TraceHub::remove(TraceSink* s) {
  sinks_.erase(std::remove(sinks_.begin(), sinks_.end(), s), sinks_.end());
  on_ = !sinks_.empty();
  if (!on_)
    for (auto* f : FifoBase::all()) f->observe(nullptr);
}

}  // namespace edflow::sim
