#include "metrics/accuracy_sources.h"

#include <fmt/format.h>

#include <stdexcept>

#include "io/imu_csv.h"
#include "synth/ground_truth.h"

namespace edflow::metrics {

namespace {

constexpr size_t kBatch = 65536;

int64_t time_base(const AccuracySource& src, const SourceInfo& info) {
  return src.relative_time ? info.first_t_us : 0;
}

// The per-event truth file, checked event by event against the input.
class PerEventTruth {
 public:
  explicit PerEventTruth(const AccuracySource& src) : src_(src) {
    if (!src.gt.empty() && !src.imu_gt()) file_ = std::make_unique<synth::GroundTruthReader>(src.gt);
  }
  // The truth at the input's next event e (as read, before any rebase).
  std::optional<synth::Velocity> next(const Event& e) {
    if (!file_) return std::nullopt;
    if (!file_->next(row_)) throw std::runtime_error(fmt::format("{}: ends before the events", src_.gt));
    if (!(row_.ev == e))
      throw std::runtime_error(fmt::format("{}:{}: event ({}, {}, {}, {}) does not match the events file's "
                                           "({}, {}, {}, {})", src_.gt, file_->line(), row_.ev.t_us, row_.ev.x,
                                           row_.ev.y, int(row_.ev.p), e.t_us, e.x, e.y, int(e.p)));
    if (src_.signal_only && row_.kind != synth::EventKind::Signal) return std::nullopt;
    return synth::Velocity{row_.vx_pps, row_.vy_pps};
  }
  void finish() {
    if (file_ && file_->next(row_)) throw std::runtime_error(fmt::format("{}: longer than the events file", src_.gt));
  }

 private:
  const AccuracySource& src_;
  std::unique_ptr<synth::GroundTruthReader> file_;
  synth::SynthEvent row_;
};

// One pass over the input for its first event, count and IMU samples; the
// stream description alone when nothing needs them (a plain reference run
// reads its input once).
std::vector<ImuSample> input_pass(const AccuracySource& src, bool full, SourceInfo& info) {
  io::ReaderOptions o = src.reader;
  o.collect_imu = src.imu_gt() && src.imu_csv.empty();
  auto reader = io::open_reader(src.input, o);
  std::vector<ImuSample> imu;
  if (full) {
    std::vector<Event> buf(kBatch);
    while (size_t n = reader->read(buf)) {
      if (info.events == 0) info.first_t_us = buf[0].t_us;
      info.events += n;
      reader->take_imu(imu);
    }
    reader->take_imu(imu);
    if (info.events == 0) throw std::runtime_error(src.input + ": no events");
  }
  info.stream = reader->info();
  return imu;
}

}  // namespace

SourceInfo inspect_source(const AccuracySource& src, bool for_host) {
  SourceInfo info;
  std::vector<ImuSample> imu = input_pass(src, src.imu_gt() || src.relative_time || for_host, info);
  const std::string format = src.imu_csv.empty() ? io::to_string(info.stream.format) : "csv";
  info.camera = ImuCameraConfig::for_format(format);
  for (const auto& s : src.imu_sets)
    if (!set_imu_parameter(info.camera, s)) throw std::invalid_argument("'" + s + "' is not an imu.* parameter");
  if (!src.imu_gt()) return info;
  if (!src.imu_csv.empty()) imu = io::read_imu_csv(src.imu_csv);
  info.imu_samples = imu.size();
  const int64_t t0 = time_base(src, info);
  for (ImuSample& s : imu) s.t_us -= t0;
  if (info.stream.width == 0 || info.stream.height == 0)
    throw std::invalid_argument(src.input + ": the sensor size is not in the file; give --width and --height "
                                "(the principal point defaults to its centre)");
  info.imu = std::make_unique<ImuFlowField>(imu, info.camera, info.stream.width, info.stream.height);
  return info;
}

void score_reference(const AccuracySource& src, const SourceInfo& info, FlowRun& run) {
  auto reader = io::open_reader(src.input, src.reader);
  PerEventTruth truth(src);
  const int64_t t0 = time_base(src, info);
  std::vector<Event> buf(kBatch);
  while (size_t n = reader->read(buf)) {
    for (size_t i = 0; i < n; ++i) {
      Event e = buf[i];
      const auto v = truth.next(e);
      e.t_us -= t0;
      run.process(e, v);
    }
  }
  truth.finish();
}

void score_rows(const AccuracySource& src, const SourceInfo& info, const std::string& rows, DeliveredFlow& out) {
  auto reader = io::open_reader(src.input, src.reader);
  PerEventTruth truth(src);
  RowsFile file(rows);
  DeliveredRow row;
  bool have = file.next(row);
  const int64_t t0 = time_base(src, info);
  std::vector<Event> buf(kBatch);
  uint64_t index = 0;
  while (size_t n = reader->read(buf)) {
    for (size_t i = 0; i < n; ++i, ++index) {
      Event e = buf[i];
      const auto v = truth.next(e);
      e.t_us -= t0;
      if (!have || row.index != index) {
        out.lost(e);  // never reached the output packer
        continue;
      }
      if (row.word) out.delivered(e, row.corner, *row.word, v);
      else out.lost(e);  // SFAST's filter mode: ABMOF never saw it
      have = file.next(row);
    }
  }
  truth.finish();
  if (have)
    throw std::runtime_error(fmt::format("{}: row for event {} but {} has only {} events", rows, row.index,
                                         src.input, index));
}

void score_host(const AccuracySource& src, const SourceInfo& info, const std::string& host, DeliveredFlow& out) {
  if (!src.gt.empty() && !src.imu_gt())
    throw std::invalid_argument("--host: per-event ground truth cannot be matched to the host's events; use --gt imu");
  HostFlowFile file(host);
  HostRow row;
  // The host's times count from the input's first event (the replay's).
  const int64_t shift = info.first_t_us - time_base(src, info);
  uint64_t received = 0;
  Event last;
  while (file.next(row)) {
    Event e = row.ev;
    e.t_us += shift;
    ++received;
    if (row.word) out.delivered(e, std::nullopt, *row.word, std::nullopt);
    else out.lost(e);  // its result word was lost: no flow
    last = e;
  }
  if (received > info.events)
    throw std::runtime_error(fmt::format("{}: {} events, more than the {} of {}", host, received, info.events,
                                         src.input));
  for (uint64_t k = received; k < info.events; ++k) out.lost(last);
}

}  // namespace edflow::metrics
