// The check every command makes once a reader is exhausted: a stream that
// gave no event, or fewer than its file declares, is a problem to name, not
// an empty result to report as if it were a measurement.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <vector>

#include "io/event_stream.h"

namespace edflow::io {

namespace {

// What the reader passed over, as "N why" phrases.
std::string skipped_summary(const ReaderCounts& c) {
  std::vector<std::string> parts;
  auto add = [&parts](uint64_t n, const char* why) {
    if (n) parts.push_back(fmt::format("{} {}", n, why));
  };
  add(c.skipped_out_of_range, "outside the sensor");
  add(c.skipped_time_backwards, "with timestamps going backwards");
  add(c.skipped_invalid, "marked invalid or without a time base");
  add(c.unknown_stream_elements, "in packets on streams the header does not describe");
  add(c.skipped_non_dvs, "non-DVS elements");
  return parts.empty() ? "nothing skipped" : fmt::format("skipped: {}", fmt::join(parts, ", "));
}

}  // namespace

std::string short_input(const EventReader& reader) {
  const ReaderCounts& c = reader.counts();
  const StreamInfo& info = reader.info();
  if (c.events == 0) return fmt::format("{}: no event read ({})", info.source, skipped_summary(c));
  // Events dropped on request (--skip-bad-events) were still in the file.
  const uint64_t seen = c.events + c.skipped_out_of_range + c.skipped_time_backwards + c.skipped_invalid;
  if (info.declared_events && seen < *info.declared_events)
    return fmt::format("{}: read {} of the {} events the file declares ({})", info.source, seen,
                       *info.declared_events, skipped_summary(c));
  return {};
}

}  // namespace edflow::io
