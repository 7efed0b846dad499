// --timeline FILE: the run as Chrome / Perfetto trace-event JSON (the
// "JSON Object Format": {"traceEvents": [...], "displayTimeUnit": "ns"}).
// Process 1 holds a track (thread) per PE with a complete event ("ph":"X")
// per item, named after its kind, and instant events ("ph":"i") for drops,
// skips, rotations and register writes at their place; process 2 holds a
// counter track ("ph":"C") per FIFO (its level) and per register (its
// value). Timestamps are microseconds with three decimals: exact
// nanoseconds. Only the window is recorded, at most max_records events;
// the file is written to FILE.tmp and renamed when the run ends (also
// after Ctrl-C or an error: the destructor closes it).
#pragma once
#include <cstdio>
#include <map>
#include <string>

#include "sim/trace_hub.h"
#include "sim/trace_window.h"

namespace edflow::sim {

class TimelineTrace final : public TraceSink {
 public:
  explicit TimelineTrace(const TraceOptions& o);
  ~TimelineTrace() override;
  TimelineTrace(const TimelineTrace&) = delete;
  TimelineTrace& operator=(const TimelineTrace&) = delete;

  void item(const Pe& pe, Tick start, Tick busy_end, Tick stall, const char* kind,
            uint64_t index) override;
  void level(const FifoBase& f, Tick t, size_t level) override;
  void instant(std::string_view place, const char* what, Tick t, uint64_t index) override;
  void value(std::string_view name, Tick t, uint64_t v) override;
  void flow(std::string_view from, Tick t_from, std::string_view to, Tick t_to, const char* what,
            uint64_t id) override;
  void finish(Tick end) override;
  uint64_t records() const { return records_; }
  bool truncated() const { return truncated_; }

 private:
  bool take(Tick t);  // in the window and within the bound (counts it)
  int track(std::string_view name, int pid);
  void put(const std::string& event);

  TraceOptions o_;
  std::string tmp_;
  std::FILE* f_ = nullptr;
  bool first_ = true;
  bool done_ = false;
  bool truncated_ = false;
  bool write_error_ = false;
  uint64_t records_ = 0;
  std::map<std::string, int, std::less<>> tracks_;  // name -> tid
};

}  // namespace edflow::sim
