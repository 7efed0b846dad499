// A PE that turns one input item into at most one output item: the shape
// of every EDFLOW PE. The derived PE says what one item costs (II and
// latency in cycles, data dependent) and does its part of the function.
#pragma once
#include <utility>

#include "models/pe/edflow_token.h"
#include "sim/pe.h"

namespace edflow::pe {

struct Cost {
  uint64_t ii = 1;          // cycles the PE is busy with the item
  uint64_t latency = 1;     // cycles from accepting to writing the result
  bool emit = true;         // false: the item leaves the stream here
  bool streaming = false;   // the result streams out column by column from
                            // `latency` on, until the PE is done with it
};

template <class In, class Out = In>
class Stage : public sim::Pe {
 public:
  SC_HAS_PROCESS(Stage);
  Stage(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
        sim::TimedFifo<In>& in, sim::TimedFifo<Out>& out)
      : Pe(name, clk), in_(in), out_(out),
        work_(stat_group().counter("work_time", "ps",
                                   "time the PE's own work took (its cycle formula), without waiting "
                                   "for streamed input or output room")) {
    SC_THREAD(run);
  }

 protected:
  // Does the PE's work on `in`, writing its result into `out`.
  virtual Cost process(In& in, Out& out) = 0;
  sim::TimedFifo<In>& input() { return in_; }

 private:
  void run() {
    while (auto x = accept(in_)) {
      if constexpr (std::is_same_v<In, Out>) {  // work in place
        step(*x, *x);
      } else {
        Out o{};
        step(*x, o);
      }
    }
    finish(out_);
  }

  // A column-streaming input is done one cycle after its last column came;
  // a streaming output hands the end time on, a whole output waits for it.
  void step(In& x, Out& o) {
    const sim::Tick upstream_end = stream_end(x);
    const Cost c = process(x, o);
    work_ += cycles(c.ii);
    sim::Tick end = accepted_at() + cycles(c.ii);
    if (upstream_end && upstream_end + cycles(1) > end) end = upstream_end + cycles(1);
    const uint64_t busy = (end - accepted_at()) / clock_domain().period();
    if (c.emit) {
      stream_end(o) = c.streaming ? end : 0;
      emit(out_, std::move(o), c.streaming ? c.latency : std::max(c.latency, busy));
    }
    retire(busy);
  }

  sim::TimedFifo<In>& in_;
  sim::TimedFifo<Out>& out_;
  sim::Counter& work_;
};

}  // namespace edflow::pe
