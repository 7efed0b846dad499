// `edflow-vp convert IN OUT`: re-writes a recording in another format
// (aedat2, aedat4, txt, csv[.gz], evt2, evt3, dat), optionally through the
// replay filter (window, crop, time scale, rate cap; io/replay_filter.h).
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/command.h"
#include "common/output_guard.h"
#include "io/event_stream.h"
#include "io/imu_csv.h"
#include "io/replay_filter.h"

namespace {

using namespace edflow::io;
using edflow::Event;

struct ConvertArgs {
  std::string in, out, format, in_format, chip, crop, rate_mode = "drop", imu_csv;
  edflow::ImuFullScale imu_fs;
  uint16_t width = 0, height = 0, out_width = 0, out_height = 0;
  bool skip_bad = false, scale = false, allow_short = false;
  double from_s = 0, to_s = -1, time_scale = 1, rate_cap = 0;
};

bool wants_filter(const ConvertArgs& a) {
  return a.from_s > 0 || a.to_s >= 0 || a.time_scale != 1 || !a.crop.empty() || a.rate_cap > 0 ||
         a.out_width || a.out_height;
}

int run(const ConvertArgs& a) {
  // OUT == IN would truncate the recording while reading it.
  edflow::output::PathCheck().input(a.in, "IN").output(a.out, "OUT").output(a.imu_csv, "--imu-csv").check();
  ReaderOptions opts;
  opts.policy = a.skip_bad ? BadDataPolicy::SkipAndCount : BadDataPolicy::Stop;
  if (!a.in_format.empty()) opts.format = parse_format(a.in_format);
  if (!a.chip.empty()) opts.chip = a.chip;
  if (a.width) opts.width = a.width;
  if (a.height) opts.height = a.height;
  opts.collect_imu = !a.imu_csv.empty();
  opts.imu_full_scale = a.imu_fs;
  std::unique_ptr<EventReader> reader = open_reader(a.in, opts);
  // The IMU stream comes from the file's reader itself: the replay filter
  // passes events only (the samples keep the file's timestamps).
  EventReader* file_reader = reader.get();
  std::unique_ptr<ImuCsvWriter> imu;
  if (!a.imu_csv.empty()) imu = std::make_unique<ImuCsvWriter>(a.imu_csv);
  std::vector<edflow::ImuSample> samples;
  uint64_t imu_written = 0;
  auto drain_imu = [&] {
    if (!imu) return;
    samples.clear();
    imu_written += file_reader->take_imu(samples);
    imu->write(samples);
  };
  const ReplayFilter* filter = nullptr;
  if (wants_filter(a)) {
    ReplayOptions r;
    r.from_us = std::llround(a.from_s * 1e6);
    if (a.to_s >= 0) r.to_us = std::llround(a.to_s * 1e6);
    r.time_scale = a.time_scale;
    if (!a.crop.empty()) r.crop = parse_crop(a.crop);
    if (a.out_width) r.width = a.out_width;
    if (a.out_height) r.height = a.out_height;
    r.scale_coordinates = a.scale;
    r.rate_cap_eps = a.rate_cap;
    r.rate_cap_mode = a.rate_mode == "delay" ? RateCapMode::Delay : RateCapMode::Drop;
    auto f = std::make_unique<ReplayFilter>(std::move(reader), r);
    filter = f.get();
    reader = std::move(f);
  }
  auto writer =
      open_writer(a.out, reader->info(), a.format.empty() ? Format::Unknown : parse_format(a.format));
  std::vector<Event> batch(1 << 16);
  uint64_t written = 0;
  while (size_t n = reader->read(batch)) {
    writer->write(std::span<const Event>(batch).first(n));
    written += n;
    drain_imu();
  }
  drain_imu();
  writer->close();  // OUT appears only now, complete (a failure above leaves none)
  if (imu) imu->close();
  const ReaderCounts& c = reader->counts();
  std::cerr << fmt::format("edflow-vp convert: {} events from {} ({}) to {}\n", written, a.in,
                           to_string(reader->info().format), a.out);
  if (imu) std::cerr << fmt::format("  {} IMU samples to {}\n", imu_written, a.imu_csv);
  if (c.skipped_non_dvs) std::cerr << fmt::format("  skipped {} non-DVS elements\n", c.skipped_non_dvs);
  if (c.skipped_time_backwards || c.skipped_out_of_range)
    std::cerr << fmt::format("  dropped {} events going back in time, {} outside the sensor (first: {})\n",
                             c.skipped_time_backwards, c.skipped_out_of_range, c.first_skipped);
  if (filter) {
    const ReplayCounts& r = filter->replay_counts();
    std::cerr << fmt::format(
        "  filter: {} before the window, {} outside the crop, {} beyond the sensor, "
        "{} dropped and {} delayed by the rate cap\n",
        r.before_window, r.outside_crop, r.outside_sensor, r.rate_dropped, r.rate_delayed);
  }
  // A --to window stops reading early: then the input is not short.
  std::string why = filter && filter->replay_counts().reached_window_end ? "" : short_input(*reader);
  if (why.empty() && written == 0) why = fmt::format("{}: no event written (the filter kept none)", a.out);
  if (!why.empty()) {
    std::cerr << "edflow-vp convert: " << (a.allow_short ? "warning: " : "error: ") << why
              << (a.allow_short ? "\n" : " (--allow-short accepts it)\n");
    if (!a.allow_short) return 1;
  }
  return 0;
}

const edflow::app::RegisterCommand reg{
    "convert", "Convert an event recording to aedat2, aedat4, txt, csv[.gz], evt2, evt3 or dat",
    [](CLI::App& sub) {
      auto a = std::make_shared<ConvertArgs>();
      sub.add_option("IN", a->in, "input event file (any readable format)")->required();
      sub.add_option("OUT", a->out, "output file; its ending picks the format unless --format")->required();
      sub.add_option("--format", a->format, "output format: aedat2, aedat4, txt, csv, evt2, evt3, dat");
      sub.add_option("--in-format", a->in_format, "read IN as this format instead of detecting it");
      sub.add_option("--chip", a->chip, "AEDAT 2.0 input: jAER chip, e.g. DAVIS346");
      sub.add_option("--width", a->width, "input sensor width (overrides the file)");
      sub.add_option("--height", a->height, "input sensor height (overrides the file)");
      sub.add_option("--imu-csv", a->imu_csv,
                     "also write the file's IMU samples (AEDAT 2.0 DAVIS, AEDAT 4.0) to this CSV "
                     "(t_us, accel g, temperature C, gyro deg/s; io/imu_csv.h)");
      sub.add_option("--imu-gyro-fs", a->imu_fs.gyro_dps,
                     "AEDAT 2.0: the gyro's full scale, deg/s (250, 500, 1000 = jAER's default, 2000)")
          ->check(CLI::IsMember({250.0, 500.0, 1000.0, 2000.0}));
      sub.add_option("--imu-accel-fs", a->imu_fs.accel_g,
                     "AEDAT 2.0: the accelerometer's full scale, g (2, 4, 8 = jAER's default, 16)")
          ->check(CLI::IsMember({2.0, 4.0, 8.0, 16.0}));
      sub.add_flag("--skip-bad", a->skip_bad, "drop and count bad events instead of stopping");
      sub.add_flag("--allow-short", a->allow_short,
                   "exit 0 for an input with no event, or fewer than it declares (default: exit 1)");
      sub.add_option("--from", a->from_s, "window start, seconds after the first event")
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--to", a->to_s, "window end (exclusive), seconds after the first event")
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--time-scale", a->time_scale, "replay N times faster (timestamps divided by N)")
          ->check(CLI::PositiveNumber);
      sub.add_option("--crop", a->crop, "X,Y,WIDTH,HEIGHT: keep this rectangle, moved to the origin");
      sub.add_option("--out-width", a->out_width, "output sensor width (events beyond it dropped)");
      sub.add_option("--out-height", a->out_height, "output sensor height (events beyond it dropped)");
      sub.add_flag("--scale", a->scale, "scale coordinates to --out-width/--out-height instead of dropping");
      sub.add_option("--rate-cap", a->rate_cap, "events per second at most")->check(CLI::NonNegativeNumber);
      sub.add_option("--rate-cap-mode", a->rate_mode, "drop (token bucket) or delay")
          ->check(CLI::IsMember({"drop", "delay"}));
      return [a] { return run(*a); };
    }};

}  // namespace
