// --vcd FILE: a value change dump for GTKWave. Signals, each under the
// hierarchical name of its block (a $scope per name component):
//   <fifo>.level           the FIFO's fill level
//   <pe>.state             0 starved (waiting for input), 1 busy, 2 back-pressured
//   <place>.<what>         a count of drops, skips, rotations, register writes
//   <register>.value       a register's value (k as built: abmof.area_threshold,
//                          the feedback's abmof.feedback_threshold)
// selected by glob patterns over "<name>.<leaf>" (TraceOptions::signals) and
// recorded in the window [from, to) (the values at `from` in $dumpvars), at
// most max_records changes. The changes come from processes running ahead
// of each other, so they are kept and sorted when the run ends; the file is
// written to FILE.tmp and renamed (also after Ctrl-C or an error).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "sim/trace_hub.h"
#include "sim/trace_window.h"

namespace edflow::sim {

class VcdTrace final : public TraceSink {
 public:
  explicit VcdTrace(const TraceOptions& o);
  ~VcdTrace() override;
  VcdTrace(const VcdTrace&) = delete;
  VcdTrace& operator=(const VcdTrace&) = delete;

  void item(const Pe& pe, Tick start, Tick busy_end, Tick stall, const char* kind,
            uint64_t index) override;
  void level(const FifoBase& f, Tick t, size_t level) override;
  void instant(std::string_view place, const char* what, Tick t, uint64_t index) override;
  void value(std::string_view name, Tick t, uint64_t v) override;
  void finish(Tick end) override;

 private:
  struct Signal {
    std::string scope, leaf;
    unsigned width;
    uint64_t initial = 0;  // its value at the window's start
    bool known = true;     // false: a register not written before the window starts (x)
    uint64_t count = 0;    // instants: the running count
    uint64_t last = 0;     // the value last recorded (a signal's reports come in time order)
    bool recorded = false;
  };
  struct Change {
    Tick t;
    uint32_t signal;
    uint64_t v;
  };
  static constexpr int kExcluded = -1;
  // The signal's index, kExcluded if no pattern selects it.
  int signal(const std::string& scope, const char* leaf, unsigned width);
  void change(int s, Tick t, uint64_t v);
  void write(Tick end);

  TraceOptions o_;
  std::vector<Signal> signals_;
  std::map<std::string, int, std::less<>> by_name_;
  std::map<const void*, int> by_object_;  // a PE's state, a FIFO's level
  std::vector<Change> changes_;
  bool truncated_ = false;
  bool done_ = false;
};

}  // namespace edflow::sim
