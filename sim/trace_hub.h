// Where the model's traces go (--timeline, --vcd): the PEs, FIFOs, drop
// places and registers tell the hub what happened, at its simulated time,
// and the hub hands it to every attached sink. Off unless a sink is
// attached: then each place pays one test of a global flag. Reports arrive
// in each process's own time order, not globally sorted (processes run
// ahead of each other: temporal decoupling); a sink that needs one order
// (VCD) sorts.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sim/time.h"
#include "sim/timed_fifo.h"

namespace edflow::sim {

class Pe;

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  // One item of a PE: busy from `start` to `busy_end`, then held `stall` by
  // a full output; `kind` names the item's kind, `index` its event.
  virtual void item(const Pe& pe, Tick start, Tick busy_end, Tick stall, const char* kind,
                    uint64_t index) = 0;
  virtual void level(const FifoBase& f, Tick t, size_t level) = 0;
  // Something at a place: a drop, a skip, a rotation, a register write.
  virtual void instant(std::string_view place, const char* what, Tick t, uint64_t index) = 0;
  // A register's (or a PE's state variable's) new value.
  virtual void value(std::string_view name, Tick t, uint64_t v) = 0;
  // A cause at one place and its effect at another (a register write
  // issued, then first used by a PE); `id` is unique per arrow.
  virtual void flow(std::string_view from, Tick t_from, std::string_view to, Tick t_to,
                    const char* what, uint64_t id) {
    (void)from, (void)t_from, (void)to, (void)t_to, (void)what, (void)id;
  }
  // The run ended at `end` (also after an interrupt or an error).
  virtual void finish(Tick end) = 0;
};

class TraceHub final : public LevelObserver {
 public:
  static TraceHub& instance();
  static bool on() { return on_; }
  // Attaches a sink; the first one makes every FIFO report its level.
  void add(TraceSink* s);
  void remove(TraceSink* s);

  void item(const Pe& pe, Tick start, Tick busy_end, Tick stall, const char* kind, uint64_t index) {
    for (auto* s : sinks_) s->item(pe, start, busy_end, stall, kind, index);
  }
  void level(const FifoBase& f, Tick t, size_t level) override {
    for (auto* s : sinks_) s->level(f, t, level);
  }
  void instant(std::string_view place, const char* what, Tick t, uint64_t index) {
    for (auto* s : sinks_) s->instant(place, what, t, index);
  }
  void value(std::string_view name, Tick t, uint64_t v) {
    for (auto* s : sinks_) s->value(name, t, v);
  }
  void flow(std::string_view from, Tick t_from, std::string_view to, Tick t_to, const char* what,
            uint64_t id) {
    for (auto* s : sinks_) s->flow(from, t_from, to, t_to, what, id);
  }

 private:
  inline static bool on_ = false;
  std::vector<TraceSink*> sinks_;
};

// For the places that report: one flag test when tracing is off.
inline void trace_instant(std::string_view place, const char* what, Tick t, uint64_t index) {
  if (TraceHub::on()) [[unlikely]] TraceHub::instance().instant(place, what, t, index);
}
inline void trace_value(std::string_view name, Tick t, uint64_t v) {
  if (TraceHub::on()) [[unlikely]] TraceHub::instance().value(name, t, v);
}
inline void trace_flow(std::string_view from, Tick t_from, std::string_view to, Tick t_to,
                       const char* what, uint64_t id) {
  if (TraceHub::on()) [[unlikely]] TraceHub::instance().flow(from, t_from, to, t_to, what, id);
}

}  // namespace edflow::sim
