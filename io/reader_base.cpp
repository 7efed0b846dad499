#include "io/reader_base.h"

#include <fmt/format.h>

namespace edflow::io {

std::string Where::str() const {
  switch (kind) {
    case Offset:
      return fmt::format("offset {}", value);
    case Line:
      return fmt::format("line {}", value);
    case PacketEvent:
      return fmt::format("offset {} (packet), event {}", value, index);
    case Index:
      return fmt::format("event {}", value);
  }
  return {};
}

ReaderBase::ReaderBase(Format format, const std::string& path, const ReaderOptions& opts) : opts_(opts) {
  info_.format = format;
  info_.source = path;
  set_size_from_file(0, 0);
}

size_t ReaderBase::read(std::span<Event> out) {
  if (pending_) std::rethrow_exception(pending_);
  size_t n = 0;
  try {
    fill(out, n);
  } catch (const FormatError&) {
    pending_ = std::current_exception();
    if (n == 0) throw;
  }
  counts_.events += n;
  return n;
}

void ReaderBase::set_size_from_file(uint32_t width, uint32_t height) {
  if (width > 65535 || height > 65535)
    throw FormatError(info_.source, "", fmt::format("sensor size {}x{} is not plausible", width, height));
  info_.width = opts_.width.value_or(static_cast<uint16_t>(width));
  info_.height = opts_.height.value_or(static_cast<uint16_t>(height));
  check_range_ = info_.width > 0 && info_.height > 0;
}

bool ReaderBase::reject_range(const Event& e, Where w) {
  if (opts_.policy == BadDataPolicy::Stop)
    fail(w,
         fmt::format("event at x={} y={} is outside the {}x{} sensor", e.x, e.y, info_.width, info_.height));
  ++counts_.skipped_out_of_range;
  note_skip(w, fmt::format("x={} y={} outside the {}x{} sensor", e.x, e.y, info_.width, info_.height));
  return false;
}

void ReaderBase::note_skip(Where w, const std::string& why) {
  if (counts_.first_skipped.empty()) counts_.first_skipped = fmt::format("{}: {}", w.str(), why);
}

bool ReaderBase::reject_coordinates(int64_t x, int64_t y, int64_t t, Where w, const char* note) {
  if (opts_.policy == BadDataPolicy::Stop) {
    if (check_range_)
      fail(w, fmt::format("event at {}x={} y={} (t={} us) is outside the {}x{} sensor", note, x, y, t,
                          info_.width, info_.height));
    fail(w, fmt::format("event at {}x={} y={} (t={} us) has a coordinate outside 0..65535", note, x, y, t));
  }
  ++counts_.skipped_out_of_range;
  note_skip(w, fmt::format("{}x={} y={} outside the sensor", note, x, y));
  return false;
}

bool ReaderBase::reject_time(const Event& e, Where w) {
  if (opts_.policy == BadDataPolicy::Stop)
    fail(w, fmt::format("timestamp goes backwards: {} us after {} us", e.t_us, last_t_));
  ++counts_.skipped_time_backwards;
  note_skip(w, fmt::format("timestamp {} us after {} us", e.t_us, last_t_));
  return false;
}

void ReaderBase::fail(Where w, const std::string& what) const {
  throw FormatError(info_.source, w.str(), what);
}

}  // namespace edflow::io
