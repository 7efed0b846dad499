// The large files the reader benchmark reads: one synthetic stream written
// in every format (through the library's writers where it has one).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "io/event_stream.h"

namespace edflow::io::bench {

// A DAVIS346-sized stream at about 4.5 Meps: each microsecond a burst of
// 1..8 events side by side on one row (what a moving edge gives), so the
// vectorised formats see realistic runs.
class SyntheticStream {
 public:
  explicit SyntheticStream(uint64_t seed = 12345) : state_(seed) {}
  void fill(std::vector<Event>& out);

 private:
  uint32_t next();
  uint64_t state_;
  int64_t t_ = 0;
};

// Writes events events of the stream as format f into path.
void write_file(Format f, const std::string& path, uint64_t events);

}  // namespace edflow::io::bench
