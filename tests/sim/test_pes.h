// Small PEs with known timing, for the core's tests.
#pragma once
#include <functional>
#include <vector>

#include "sim/pe.h"

namespace edflow::test {

using sim::Tick;

// Emits item i at time times[i] (blocking, or dropping with try_push).
class SourcePe : public sim::Pe {
 public:
  SC_HAS_PROCESS(SourcePe);
  SourcePe(const sc_core::sc_module_name& n, const sim::ClockDomain& clk, std::vector<Tick> times,
           sim::TimedFifo<uint64_t>& out, bool drop_when_full = false)
      : Pe(n, clk), times_(std::move(times)), out_(out), drop_(drop_when_full) {
    SC_THREAD(run);
  }
  std::vector<uint64_t> dropped;

 private:
  void run() {
    for (uint64_t i = 0; i < times_.size(); ++i) {
      start_item_at(times_[i]);
      if (drop_) {
        if (!out_.try_push(i, accepted_at())) dropped.push_back(i);
      } else {
        emit(out_, i, 0);
      }
      retire(0);
    }
    finish(out_);
  }
  std::vector<Tick> times_;
  sim::TimedFifo<uint64_t>& out_;
  bool drop_;
};

// A pipelined stage: II and latency per item from functions of the item.
class StagePe : public sim::Pe {
 public:
  SC_HAS_PROCESS(StagePe);
  StagePe(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
          sim::TimedFifo<uint64_t>& in, sim::TimedFifo<uint64_t>& out,
          std::function<uint64_t(uint64_t)> ii, std::function<uint64_t(uint64_t)> lat)
      : Pe(n, clk), in_(in), out_(out), ii_(std::move(ii)), lat_(std::move(lat)) {
    SC_THREAD(run);
  }

 private:
  void run() {
    while (auto x = accept(in_)) {
      emit(out_, *x, lat_(*x));
      retire(ii_(*x));
    }
    finish(out_);
  }
  sim::TimedFifo<uint64_t>& in_;
  sim::TimedFifo<uint64_t>& out_;
  std::function<uint64_t(uint64_t)> ii_, lat_;
};

// Reads everything with a fixed II, recording when each item was read and,
// optionally, how full the FIFO was at that moment.
class SinkPe : public sim::Pe {
 public:
  SC_HAS_PROCESS(SinkPe);
  SinkPe(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
         sim::TimedFifo<uint64_t>& in, uint64_t ii, bool sample_level = false)
      : Pe(n, clk), in_(in), ii_cycles_(ii), sample_level_(sample_level) {
    SC_THREAD(run);
  }
  std::vector<std::pair<uint64_t, Tick>> got;
  std::vector<size_t> levels;

 private:
  void run() {
    for (;;) {
      if (sample_level_) levels.push_back(in_.level_at_reader(ready()));
      auto x = accept(in_);
      if (!x) break;
      got.emplace_back(*x, accepted_at());
      retire(ii_cycles_);
    }
    finish();
  }
  sim::TimedFifo<uint64_t>& in_;
  uint64_t ii_cycles_;
  bool sample_level_;
};

}  // namespace edflow::test
