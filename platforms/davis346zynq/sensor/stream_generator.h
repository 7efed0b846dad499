// Event streams made on the fly for what-if runs and timing measurements,
// with no file: `edflow-vp run --generate PATTERN:key=value,...`.
//   random  uniform random pixels                       (rate_meps, events, seed, width, height)
//   rows    every event on another row (AER worst case)  (rate_meps, events, width, height)
//   row     all events of a microsecond on one row       (rate_meps, events, width, height)
// Timestamps are integer microseconds, so at rate R about R events share
// each timestamp, as a sensor's readout groups them.
#pragma once
#include <random>
#include <string>

#include "io/event_stream.h"

namespace edflow::davis {

class StreamGenerator final : public io::EventReader {
 public:
  // Throws std::invalid_argument naming the bad part of the spec.
  explicit StreamGenerator(const std::string& spec);
  size_t read(std::span<Event> out) override;
  const io::StreamInfo& info() const override { return info_; }
  const io::ReaderCounts& counts() const override { return counts_; }

 private:
  enum class Pattern { Random, Rows, Row };
  Event make(uint64_t i);
  // The Random pattern over out: make()'s events without its per-event
  // switch, and with W, H given (the DAVIS346's 346 x 260, the default)
  // the modulo by a constant, a multiply where `% w` was a 64-bit divide
  // (two per event); 0: the size of info_.
  template <uint32_t W, uint32_t H>
  void fill_random(std::span<Event> out);

  Pattern pattern_ = Pattern::Random;
  double rate_eps_ = 1e6;
  uint64_t events_ = 1'000'000;
  uint64_t next_ = 0;
  std::mt19937_64 rng_{1};
  io::StreamInfo info_;
  io::ReaderCounts counts_;
};

}  // namespace edflow::davis
