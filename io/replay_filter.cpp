#include "io/replay_filter.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace edflow::io {

std::string replay_time_problem(int64_t t_us) {
  if (t_us >= 0 && t_us <= kMaxReplayUs) return "";
  return fmt::format("timestamp {} us after the first event is beyond the {} us (208 days) a replay can hold",
                     t_us, kMaxReplayUs);
}

Crop parse_crop(const std::string& text) {
  std::istringstream in(text);
  long v[4];
  char sep;
  if (!(in >> v[0] >> sep) || sep != ',' || !(in >> v[1] >> sep) || sep != ',' || !(in >> v[2] >> sep) ||
      sep != ',' || !(in >> v[3]) || !in.eof())
    throw std::invalid_argument(fmt::format("crop '{}': expected X,Y,WIDTH,HEIGHT", text));
  for (long x : v)
    if (x < 0 || x > 65535)
      throw std::invalid_argument(fmt::format("crop '{}': values must be 0..65535", text));
  if (v[2] == 0 || v[3] == 0) throw std::invalid_argument(fmt::format("crop '{}': empty rectangle", text));
  return {static_cast<uint16_t>(v[0]), static_cast<uint16_t>(v[1]), static_cast<uint16_t>(v[2]),
          static_cast<uint16_t>(v[3])};
}

// The batch: with a window's end, how far the reader reads ahead of it
// shows in its counts (skipped non-DVS elements...), so it stays as it was,
// 65536 events; without one the reader reads to its end either way, and
// 4096 events (64 KB, what the sensor asks for) are not 1 MB zeroed and
// page-faulted at the start (0.5 % of a 2 M-event synthetic run) and
// streamed through the L2 cache.
static size_t batch_events(const ReplayOptions& opts) { return opts.to_us ? size_t{1} << 16 : size_t{1} << 12; }

ReplayFilter::ReplayFilter(std::unique_ptr<EventReader> inner, const ReplayOptions& opts)
    : inner_(std::move(inner)), opts_(opts), info_(inner_->info()), batch_(batch_events(opts)) {
  if (!(opts_.time_scale > 0) || !std::isfinite(opts_.time_scale))
    throw std::invalid_argument(fmt::format("time scale must be > 0, got {}", opts_.time_scale));
  if (opts_.from_us < 0) throw std::invalid_argument("--from must not be negative");
  if (opts_.to_us && *opts_.to_us <= opts_.from_us)
    throw std::invalid_argument(
        fmt::format("empty window: --to {} us <= --from {} us", *opts_.to_us, opts_.from_us));
  if (opts_.rate_cap_eps < 0) throw std::invalid_argument("rate cap must be >= 0");
  if (opts_.crop) {
    info_.width = opts_.crop->width;
    info_.height = opts_.crop->height;
  }
  in_width_ = info_.width;
  in_height_ = info_.height;
  if (opts_.width) info_.width = *opts_.width;
  if (opts_.height) info_.height = *opts_.height;
  if (opts_.scale_coordinates && (in_width_ == 0 || in_height_ == 0 || info_.width == 0 || info_.height == 0))
    throw std::invalid_argument("scaling coordinates needs the input's sensor size and the output's");
  unscaled_ = opts_.time_scale == 1.0;
  inv_scale_ = 1.0 / opts_.time_scale;
  burst_ = opts_.burst_events > 0 ? opts_.burst_events : std::max(1.0, opts_.rate_cap_eps * 1e-3);
  tokens_ = burst_;
  plain_ = !opts_.crop && !opts_.scale_coordinates && unscaled_ && opts_.rate_cap_eps == 0;
}

size_t ReplayFilter::read(std::span<Event> out) {
  if (pending_) std::rethrow_exception(pending_);
  size_t n = 0;
  while (n < out.size() && !done_) {
    if (next_ == filled_) {
      // As the readers do: the events already passed go out first, the
      // error that ended the input comes on the next call.
      try {
        filled_ = inner_->read(batch_);
      } catch (const FormatError&) {
        pending_ = std::current_exception();
        if (n == 0) throw;
        filled_ = 0;
      }
      next_ = 0;
      if (filled_ == 0) break;
    }
    if (plain_ && started_) {
      n = pass_plain(out, n);
      continue;
    }
    Event e = batch_[next_++];
    ++counts_.read;
    if (pass(e)) out[n++] = e;
  }
  counts_.passed += n;
  return n;
}

// pass() for a plain replay, the common case (steps 1, 3 and 4 at scale 1),
// over the rest of the batch or until `out` is full: the options and the
// counts in locals, where through members every event's stores made the
// compiler reload them. Returns the new fill of `out`.
size_t ReplayFilter::pass_plain(std::span<Event> out, size_t n) {
  const Event* in = batch_.data();
  const int64_t t0 = t0_, from = opts_.from_us;
  const bool windowed = opts_.to_us.has_value();
  const int64_t to = windowed ? *opts_.to_us : 0;
  // A size of 0 (unknown) checks nothing: no coordinate reaches 0x10000.
  const uint32_t x_end = info_.width ? info_.width : 0x10000u, y_end = info_.height ? info_.height : 0x10000u;
  uint64_t before = 0, outside = 0;
  size_t i = next_;
  const size_t first = i;
  bool end = false;
  Event* dst = out.data();
  while (i < filled_ && n < out.size()) {
    const Event& e = in[i++];
    const int64_t rel = e.t_us - t0;
    if (rel < from) {
      ++before;
      continue;
    }
    if (windowed && rel >= to) {
      end = true;  // not part of the replay (pass(): read is not counted)
      break;
    }
    if ((uint32_t{e.x} >= x_end) | (uint32_t{e.y} >= y_end)) {
      ++outside;
      continue;
    }
    // The event copied whole, then its time: built in a local first, its
    // fields were stored apart and reloaded as one word across them (a
    // store-forwarding stall on every event: ~75 % of this loop's time).
    dst[n] = e;
    dst[n].t_us = rel - from;
    ++n;
  }
  counts_.read += i - first - (end ? 1 : 0);
  counts_.before_window += before;
  counts_.outside_sensor += outside;
  if (end) counts_.reached_window_end = done_ = true;
  next_ = i;
  return n;
}

bool ReplayFilter::pass(Event& e) {
  if (!started_) {
    started_ = true;
    t0_ = e.t_us;
  }
  const int64_t rel = e.t_us - t0_;
  if (rel < opts_.from_us) {
    ++counts_.before_window;
    return false;
  }
  if (opts_.to_us && rel >= *opts_.to_us) {
    counts_.reached_window_end = done_ = true;
    --counts_.read;  // not part of the replay: it only showed the window's end
    return false;
  }
  if (opts_.crop) {
    const Crop& c = *opts_.crop;
    if (e.x < c.x || e.y < c.y || e.x - c.x >= c.width || e.y - c.y >= c.height) {
      ++counts_.outside_crop;
      return false;
    }
    e.x = static_cast<uint16_t>(e.x - c.x);
    e.y = static_cast<uint16_t>(e.y - c.y);
  }
  if (opts_.scale_coordinates) {
    e.x = static_cast<uint16_t>(uint32_t{e.x} * info_.width / in_width_);
    e.y = static_cast<uint16_t>(uint32_t{e.y} * info_.height / in_height_);
  }
  if ((info_.width && e.x >= info_.width) || (info_.height && e.y >= info_.height)) {
    ++counts_.outside_sensor;
    return false;
  }
  // Exact integers at scale 1; otherwise round half away from zero (t >= 0 here).
  const int64_t shifted = rel - opts_.from_us;
  e.t_us = unscaled_ ? shifted : static_cast<int64_t>(static_cast<double>(shifted) * inv_scale_ + 0.5);
  return opts_.rate_cap_eps > 0 ? rate_limit(e) : true;
}

bool ReplayFilter::rate_limit(Event& e) {
  const double t = static_cast<double>(e.t_us);
  const double period_us = 1e6 / opts_.rate_cap_eps;
  if (opts_.rate_cap_mode == RateCapMode::Delay) {
    const double leave = std::max(t, next_free_us_);
    if (leave > t) ++counts_.rate_delayed;
    next_free_us_ = leave + period_us;
    e.t_us = std::llround(leave);
    return true;
  }
  tokens_ = std::min(burst_, tokens_ + (t - last_refill_us_) * opts_.rate_cap_eps * 1e-6);
  last_refill_us_ = t;
  if (tokens_ < 1.0) {
    ++counts_.rate_dropped;
    return false;
  }
  tokens_ -= 1.0;
  return true;
}

}  // namespace edflow::io
