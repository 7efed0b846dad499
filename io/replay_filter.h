// The replay adapter: wraps a reader and shapes its stream for the virtual
// camera (time scale, time window, crop, resolution, rate cap), pulling one
// fixed-size batch at a time, so memory stays constant for any file.
//
// Semantics, in the order they apply to each event:
//  1. Window: t_rel = t - (first event's t). Events with t_rel < from_us are
//     dropped; reading stops at the first event with t_rel >= to_us (readers
//     hand out times in order, so none can follow inside the window).
//  2. Crop {x, y, width, height}: events outside the rectangle are dropped;
//     the rest move by (-x, -y), and the output sensor is width x height.
//  3. Resolution override: the output sensor's size. By default events at
//     or beyond it are dropped (coordinates kept); with scale_coordinates,
//     x and y are scaled instead, x_out = floor(x * W_out / W_in), so a
//     recording fills a larger or smaller sensor (the what-if of another
//     resolution; events are neither added nor merged).
//  4. Time: t_out = round((t_rel - from_us) / time_scale). time_scale 2 plays
//     twice as fast (timestamps halve); 0.5 plays at half speed. Output
//     timestamps start near 0.
//  5. Rate cap (events per second of output time), two modes:
//     Drop  - a token bucket of `burst` events refilled at the cap; an event
//             finding it empty is dropped, like a saturated sensor link.
//     Delay - no event is lost; each leaves at least 1/cap s after the one
//             before, like a bandwidth-limited bus (latency may grow).
// Every dropped or delayed event is counted in ReplayCounts by reason.
#pragma once
#include <cstdint>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/event_stream.h"

namespace edflow::io {

struct Crop {
  uint16_t x = 0, y = 0, width = 0, height = 0;
};
// Parses "X,Y,WIDTH,HEIGHT"; throws std::invalid_argument.
Crop parse_crop(const std::string& text);

// The longest time after its first event a replay reaches: the platform
// counts time in 64-bit picoseconds (sim/time.h), which hold 213 days.
inline constexpr int64_t kMaxReplayUs = 18'000'000'000'000;  // 208 days
// Why an event t_us into a replay (the replay's output time, or a file's
// time after its first event) cannot be replayed; "" if it can. The one
// check `run` (the sensor) and `inspect` (the file's span) make.
std::string replay_time_problem(int64_t t_us);

enum class RateCapMode { Drop, Delay };

struct ReplayOptions {
  double time_scale = 1.0;       // > 0
  int64_t from_us = 0;           // window start, us after the first event
  std::optional<int64_t> to_us;  // window end (exclusive)
  std::optional<Crop> crop;
  std::optional<uint16_t> width;  // output sensor size override
  std::optional<uint16_t> height;
  bool scale_coordinates = false;  // scale to the override instead of dropping
  double rate_cap_eps = 0;         // 0: no cap
  RateCapMode rate_cap_mode = RateCapMode::Drop;
  double burst_events = 0;  // Drop mode bucket size; 0: one ms at the cap (at least 1)
};

struct ReplayCounts {
  uint64_t read = 0;    // events taken from the reader
  uint64_t passed = 0;  // events handed out
  uint64_t before_window = 0;
  uint64_t outside_crop = 0;
  uint64_t outside_sensor = 0;  // beyond the resolution override
  uint64_t rate_dropped = 0;
  uint64_t rate_delayed = 0;
  bool reached_window_end = false;
};

class ReplayFilter final : public EventReader {
 public:
  // Throws std::invalid_argument for options that make no sense.
  ReplayFilter(std::unique_ptr<EventReader> inner, const ReplayOptions& opts);

  size_t read(std::span<Event> out) override;
  const StreamInfo& info() const override { return info_; }
  const ReaderCounts& counts() const override { return inner_->counts(); }
  const ReplayCounts& replay_counts() const { return counts_; }

 private:
  bool pass(Event& e);  // false: dropped (counted)
  size_t pass_plain(std::span<Event> out, size_t n);
  bool rate_limit(Event& e);

  std::unique_ptr<EventReader> inner_;
  ReplayOptions opts_;
  StreamInfo info_;
  ReplayCounts counts_;
  std::exception_ptr pending_;  // the input's error, once the events before it are out
  std::vector<Event> batch_;
  size_t next_ = 0, filled_ = 0;
  bool started_ = false, done_ = false;
  int64_t t0_ = 0;
  uint16_t in_width_ = 0, in_height_ = 0;  // the size before the override
  bool unscaled_ = true;
  bool plain_ = false;  // no crop, coordinate scaling, time scale or rate cap (pass_plain)
  double inv_scale_ = 1.0;
  double tokens_ = 0, last_refill_us_ = 0, burst_ = 0, next_free_us_ = 0;
};

}  // namespace edflow::io
