#include "io/imu_csv.h"

#include <fmt/format.h>

#include <charconv>

#include "io/line_source.h"
#include "io/text_sink.h"

namespace edflow::io {

ImuCsvWriter::ImuCsvWriter(const std::string& path) : sink_(std::make_unique<TextSink>(path)) {
  sink_->write(kImuCsvHeader);
}

ImuCsvWriter::~ImuCsvWriter() = default;

void ImuCsvWriter::write(std::span<const ImuSample> samples) {
  fmt::memory_buffer buf;
  // 9 significant digits: a float reads back exactly.
  for (const ImuSample& s : samples)
    fmt::format_to(std::back_inserter(buf), "{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", s.t_us,
                   s.accel_g[0], s.accel_g[1], s.accel_g[2], s.temperature_c, s.gyro_dps[0], s.gyro_dps[1],
                   s.gyro_dps[2]);
  sink_->write({buf.data(), buf.size()});
}

void ImuCsvWriter::close() { sink_->close(); }

namespace {

// The next comma-separated field of line as a T; fails naming the column.
template <class T>
T field(LineSource& src, std::string_view& rest, const char* column) {
  const size_t comma = rest.find(',');
  const std::string_view f = rest.substr(0, comma);
  rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  T v{};
  auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc() || p != f.data() + f.size())
    src.fail(fmt::format("column {}: cannot read '{}' as a number", column, f));
  return v;
}

}  // namespace

std::vector<ImuSample> read_imu_csv(const std::string& path) {
  LineSource src(path);
  std::string_view line;
  if (!src.next(line) || std::string(line) + "\n" != kImuCsvHeader)
    src.fail(fmt::format("expected the IMU table's header '{}'",
                         std::string_view(kImuCsvHeader, std::char_traits<char>::length(kImuCsvHeader) - 1)));
  std::vector<ImuSample> out;
  while (src.next(line)) {
    if (line.empty()) continue;
    ImuSample s;
    std::string_view rest = line;
    s.t_us = field<int64_t>(src, rest, "t_us");
    for (int i = 0; i < 3; ++i) s.accel_g[i] = field<float>(src, rest, "accel");
    s.temperature_c = field<float>(src, rest, "temperature_c");
    for (int i = 0; i < 3; ++i) s.gyro_dps[i] = field<float>(src, rest, "gyro");
    if (!rest.empty()) src.fail("more than the 8 columns of the header");
    if (!out.empty() && s.t_us < out.back().t_us)
      src.fail(fmt::format("timestamp {} us goes back from {} us", s.t_us, out.back().t_us));
    out.push_back(s);
  }
  return out;
}

}  // namespace edflow::io
