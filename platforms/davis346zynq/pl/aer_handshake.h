// The cost of the sensor's word-serial AER handshake per event (thesis
// §5.3.3), as plain C++ the DVS state machine (dvs_state_machine.h) calls
// and a re-timer of the front end can call on a recorded handshake kind:
// an event on a new row needs the row word and a column word, the second
// event of a row group one column word after 5 cycles, further ones 8
// cycles each. A row group is a run of events with the same y and the same
// timestamp, as the sensor's row readout groups them.
//
// The kind depends only on the sequence of events the state machine sees
// (not on timing), so it can be recorded once; the cycles follow from the
// aer.* parameters.
#pragma once
#include <cstdint>

#include "platforms/davis346zynq/platform_config.h"

namespace edflow::davis {

// Which handshake an event needs.
enum class AerHandshake : uint8_t { new_row = 0, second_col = 1, col = 2 };

// The row groups of the events seen so far.
class AerRowGroups {
 public:
  AerHandshake next(uint16_t y, int64_t t_us) {
    if (!have_row_ || y != row_ || t_us != row_t_us_) {
      have_row_ = true;
      row_ = y;
      row_t_us_ = t_us;
      in_row_ = 1;
      return AerHandshake::new_row;
    }
    return ++in_row_ == 2 ? AerHandshake::second_col : AerHandshake::col;
  }

 private:
  bool have_row_ = false;
  uint16_t row_ = 0;
  int64_t row_t_us_ = 0;
  int in_row_ = 0;  // events so far in the current row group
};

// The aer.* cycle counts, fixed for a run: read once when it starts, not
// through the configuration per event.
struct AerCycles {
  uint64_t new_row = 0, second_col = 0, col = 0;

  static AerCycles of(const AerConfig& cfg) {
    return {static_cast<uint64_t>(cfg.row_cycles + cfg.col_cycles),
            static_cast<uint64_t>(cfg.second_col_cycles.get()), static_cast<uint64_t>(cfg.col_cycles.get())};
  }
  uint64_t cycles(AerHandshake h) const {
    return h == AerHandshake::new_row ? new_row : h == AerHandshake::second_col ? second_col : col;
  }
};

// The DVS FIFO's "full" level as the state machine checks it: depth less
// the almost-full margin (aer.dvs_fifo_almost_full), at least 1.
inline size_t dvs_fifo_full_level(size_t depth, const AerConfig& cfg) {
  const auto margin = static_cast<size_t>(cfg.dvs_fifo_almost_full.get());
  return depth > margin ? depth - margin : 1;
}

}  // namespace edflow::davis
