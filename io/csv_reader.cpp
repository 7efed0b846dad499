// The event table the golden files use: a header `i,t_us,x,y,p` (or
// `t_us,x,y,p`), one event per row, integers only; plain or gzip. An
// optional first line `# sensor_size W H` (written by the CSV writer) gives
// the sensor size, which the golden files do not carry.
#include <fmt/format.h>

#include <charconv>
#include <string>

#include "io/formats.h"
#include "io/line_source.h"
#include "io/reader_base.h"

namespace edflow::io {

namespace {

template <typename T>
bool parse_int(std::string_view& s, T& v) {
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc()) return false;
  s.remove_prefix(static_cast<size_t>(ptr - s.data()));
  return true;
}

class CsvReader final : public ReaderBase {
 public:
  CsvReader(const std::string& path, const ReaderOptions& opts)
      : ReaderBase(Format::Csv, path, opts), lines_(path) {
    std::string_view line;
    if (!lines_.next(line))
      throw FormatError(path, "line 1", "empty file: expected the header `i,t_us,x,y,p`");
    if (line.starts_with("# sensor_size ")) {
      std::string_view rest = line.substr(14);
      unsigned w = 0, h = 0;
      if (!parse_int(rest, w) || rest.empty() || rest[0] != ' ' ||
          (rest.remove_prefix(1), !parse_int(rest, h)))
        lines_.fail("expected `# sensor_size WIDTH HEIGHT`");
      set_size_from_file(w, h);
      if (!lines_.next(line)) lines_.fail("missing the header `i,t_us,x,y,p` after the sensor size");
    }
    if (line == "i,t_us,x,y,p")
      with_index_ = true;
    else if (line != "t_us,x,y,p")
      lines_.fail(
          fmt::format("expected the header `i,t_us,x,y,p` or `t_us,x,y,p`, found `{}`", line.substr(0, 60)));
  }

  void fill(std::span<Event> out, size_t& n) override {
    std::string_view line;
    while (n < out.size() && lines_.next(line)) {
      if (line.empty()) continue;
      Event e;
      if (parse_row(line, e) && accept(e, {Where::Line, lines_.line_number()})) out[n++] = e;
    }
  }

 private:
  // False when the row is dropped (coordinates outside the Event type, under SkipAndCount).
  bool parse_row(std::string_view s, Event& e) {
    const std::string_view row = s;
    auto field = [&](auto& v, bool last) {
      if (!parse_int(s, v)) return false;
      if (last) return s.empty();
      if (s.empty() || s[0] != ',') return false;
      s.remove_prefix(1);
      return true;
    };
    uint64_t index = 0;
    int64_t t = 0, x = 0, y = 0;
    int p = 0;
    bool ok = (!with_index_ || field(index, false)) && field(t, false) && field(x, false) &&
              field(y, false) && field(p, true);
    if (!ok)
      lines_.fail(fmt::format("expected {}, found `{}`",
                              with_index_ ? "5 integers i,t_us,x,y,p" : "4 integers t_us,x,y,p",
                              row.substr(0, 80)));
    if (p != 0 && p != 1) lines_.fail(fmt::format("polarity must be 0 or 1, found {}", p));
    if (x < 0 || y < 0 || x > 65535 || y > 65535)
      return reject_coordinates(x, y, t, {Where::Line, lines_.line_number()});
    e = {t, static_cast<uint16_t>(x), static_cast<uint16_t>(y), static_cast<uint8_t>(p)};
    return true;
  }

  LineSource lines_;
  bool with_index_ = false;
};

}  // namespace

std::unique_ptr<EventReader> make_csv_reader(const std::string& path, const ReaderOptions& opts) {
  return std::make_unique<CsvReader>(path, opts);
}

}  // namespace edflow::io
