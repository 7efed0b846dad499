// `edflow-vp inspect FILE`: what a recording holds (format, sensor, count,
// duration, polarity balance, mean and peak rate over 1 ms windows) and the
// timestamp and coordinate anomalies found in it.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/command.h"
#include "sim/report.h"
#include "io/event_stream.h"
#include "io/replay_filter.h"
#include "io/stream_stats.h"

namespace {

using namespace edflow::io;
using edflow::Event;

struct InspectArgs {
  std::string file, format, chip;
  uint16_t width = 0, height = 0;
  bool json = false, strict = false, allow_short = false;
};

// error: what stopped the reading (a cut or corrupt file), after the
// events before it were counted.
// What `run` would refuse in the file's times (io::replay_time_problem), or "".
std::string unreplayable(const StreamStats& s) {
  if (!s.events) return "";
  // last_t >= first_t (readers hand out times in order): the difference
  // fits in uint64 even across the whole int64 range.
  const uint64_t span = static_cast<uint64_t>(s.last_t) - static_cast<uint64_t>(s.first_t);
  constexpr uint64_t kMax = std::numeric_limits<int64_t>::max();
  const std::string why = replay_time_problem(static_cast<int64_t>(std::min(span, kMax)));
  return why.empty() ? "" : "the last event's " + why + ": `run` cannot replay it";
}

std::vector<std::string> anomalies(const ReaderCounts& c, const StreamStats& s, const std::string& error) {
  std::vector<std::string> out;
  if (!error.empty()) out.push_back(fmt::format("reading stopped after {} events: {}", s.events, error));
  if (std::string why = unreplayable(s); !why.empty()) out.push_back(why);
  for (const auto& note : c.notes) out.push_back(note);
  if (c.unknown_stream_packets && c.notes.empty())
    out.push_back(
        fmt::format("{} packets on streams the header does not describe", c.unknown_stream_packets));
  if (c.skipped_time_backwards)
    out.push_back(fmt::format("{} events with timestamps going backwards", c.skipped_time_backwards));
  if (c.skipped_out_of_range)
    out.push_back(fmt::format("{} events outside the sensor", c.skipped_out_of_range));
  if (!c.first_skipped.empty()) out.push_back(fmt::format("first dropped event: {}", c.first_skipped));
  if (c.skipped_invalid)
    out.push_back(fmt::format("{} events marked invalid by the file", c.skipped_invalid));
  if (s.long_gaps)
    out.push_back(fmt::format("{} gaps of {} ms or more without events (longest {:.3f} ms)", s.long_gaps,
                              StreamStats::kLongGapUs / 1000, s.longest_gap_us / 1000.0));
  return out;
}

nlohmann::json to_json(const InspectArgs& a, const StreamInfo& info, const ReaderCounts& c,
                       const StreamStats& s, const std::string& error) {
  return {{"schema_version", 1},
          {"file", a.file},
          {"format", to_string(info.format)},
          {"chip", info.chip},
          {"width", info.width},
          {"height", info.height},
          {"events", s.events},
          {"on_fraction", s.on_fraction()},
          {"first_t_us", s.first_t},
          {"last_t_us", s.last_t},
          {"duration_us", s.duration_us()},
          {"mean_rate_eps", s.mean_rate()},
          {"peak_rate_eps_1ms", s.peak_rate()},
          {"peak_window_start_us", s.peak_window_start},
          {"equal_timestamps", s.equal_timestamps},
          {"skipped",
           {{"non_dvs", c.skipped_non_dvs},
            {"frames", c.frames},
            {"imu_samples", c.imu_samples},
            {"triggers", c.triggers},
            {"time_backwards", c.skipped_time_backwards},
            {"out_of_range", c.skipped_out_of_range},
            {"invalid", c.skipped_invalid}}},
          {"anomalies", anomalies(c, s, error)},
          {"error", error}};
}

void print_text(const InspectArgs& a, const StreamInfo& info, const ReaderCounts& c, const StreamStats& s,
                const std::string& error) {
  fmt::print("file:       {}\n", a.file);
  fmt::print("format:     {}{}\n", to_string(info.format), info.chip.empty() ? "" : " (" + info.chip + ")");
  if (info.width)
    fmt::print("sensor:     {} x {}\n", info.width, info.height);
  else
    fmt::print("sensor:     not in the file (largest x {}, y {})\n", s.max_x, s.max_y);
  if (s.events)
    fmt::print("events:     {} (ON {:.1f} %, OFF {:.1f} %)\n", s.events, 100 * s.on_fraction(),
               100 * (1 - s.on_fraction()));
  else
    fmt::print("events:     0\n");
  fmt::print("duration:   {:.6f} s (t {} .. {} us)\n", s.duration_us() / 1e6, s.first_t, s.last_t);
  fmt::print("rate:       mean {:.1f} kev/s, peak {:.1f} kev/s (1 ms window at +{:.3f} s)\n",
             s.mean_rate() / 1e3, s.peak_rate() / 1e3, s.peak_window_start / 1e6);
  if (c.skipped_non_dvs)
    fmt::print("other data: {} skipped ({} frames, {} IMU samples, {} triggers)\n", c.skipped_non_dvs,
               c.frames, c.imu_samples, c.triggers);
  auto list = anomalies(c, s, error);
  fmt::print("anomalies:{}\n", list.empty() ? "  none" : "");
  for (auto& line : list) fmt::print("  - {}\n", line);
}

int run(const InspectArgs& a) {
  ReaderOptions opts;
  // Count bad events rather than stop, so all of them show in the report.
  opts.policy = a.strict ? BadDataPolicy::Stop : BadDataPolicy::SkipAndCount;
  if (!a.format.empty()) opts.format = parse_format(a.format);
  if (!a.chip.empty()) opts.chip = a.chip;
  if (a.width) opts.width = a.width;
  if (a.height) opts.height = a.height;
  auto reader = open_reader(a.file, opts);
  StreamStats stats;
  // A reader hands out the events before a problem, then throws: the
  // report covers everything before it.
  std::vector<Event> batch(1 << 16);
  std::string error;
  try {
    while (size_t n = reader->read(batch)) stats.add(std::span<const Event>(batch).first(n));
  } catch (const FormatError& e) {
    error = e.what();  // report what was read before the problem too
  }
  if (a.json)
    std::cout << edflow::sim::dump_json(to_json(a, reader->info(), reader->counts(), stats, error)) << "\n";
  else
    print_text(a, reader->info(), reader->counts(), stats, error);
  if (!error.empty()) {
    std::cerr << "edflow-vp inspect: stopped: " << error << "\n";
    return 1;
  }
  if (std::string why = unreplayable(stats); !why.empty()) {
    std::cerr << "edflow-vp inspect: " << a.file << ": " << why << "\n";
    return 1;
  }
  if (std::string why = short_input(*reader); !why.empty() && !a.allow_short) {
    std::cerr << "edflow-vp inspect: " << why << " (--allow-short accepts it)\n";
    return 1;
  }
  return 0;
}

const edflow::app::RegisterCommand reg{
    "inspect", "Describe an event recording: format, size, events, rates, anomalies", [](CLI::App& sub) {
      auto a = std::make_shared<InspectArgs>();
      sub.add_option("FILE", a->file, "event file (aedat2/3.1/4, txt, evt2/3, dat, hdf5, csv[.gz])")
          ->required();
      sub.add_option("--format", a->format, "read as this format instead of detecting it");
      sub.add_option("--chip", a->chip, "AEDAT 2.0: jAER chip, e.g. DAVIS346 (overrides # AEChip:)");
      sub.add_option("--width", a->width, "sensor width in pixels (overrides the file)");
      sub.add_option("--height", a->height, "sensor height in pixels (overrides the file)");
      sub.add_flag("--json", a->json, "print a JSON report instead of text");
      sub.add_flag("--strict", a->strict, "stop at the first bad event instead of counting them");
      sub.add_flag("--allow-short", a->allow_short,
                   "exit 0 for a file with no event, or fewer than it declares (default: exit 1)");
      return [a] { return run(*a); };
    }};

}  // namespace
