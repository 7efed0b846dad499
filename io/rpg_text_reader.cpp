// RPG / Event Camera Dataset text: one event per line `t x y p`, t in
// seconds (decimal), fields separated by spaces or tabs; an optional first
// line `width height`. Timestamps become integer microseconds, rounded.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <string>

#include "io/formats.h"
#include "io/line_source.h"
#include "io/reader_base.h"

namespace edflow::io {

namespace {

void skip_blanks(std::string_view& s) {
  while (!s.empty() && (s[0] == ' ' || s[0] == '\t')) s.remove_prefix(1);
}

template <typename T>
bool take(std::string_view& s, T& v) {
  skip_blanks(s);
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || (ptr != s.data() + s.size() && *ptr != ' ' && *ptr != '\t')) return false;
  s.remove_prefix(static_cast<size_t>(ptr - s.data()));
  return true;
}

bool at_end(std::string_view s) {
  skip_blanks(s);
  return s.empty();
}

class RpgTextReader final : public ReaderBase {
 public:
  RpgTextReader(const std::string& path, const ReaderOptions& opts)
      : ReaderBase(Format::RpgText, path, opts), lines_(path) {
    std::string_view line;
    if (!lines_.next(line)) return;
    std::string_view s = line;
    unsigned w = 0, h = 0;
    if (take(s, w) && take(s, h) && at_end(s)) {
      set_size_from_file(w, h);
    } else {
      pending_ = std::string(line);  // the first line is already an event
      has_pending_ = true;
    }
  }

  void fill(std::span<Event> out, size_t& n) override {
    if (has_pending_ && !out.empty()) {
      has_pending_ = false;
      Event e;
      if (parse(pending_, e)) out[n++] = e;
    }
    std::string_view line;
    while (n < out.size() && lines_.next(line)) {
      if (at_end(line)) continue;
      Event e;
      if (parse(line, e)) out[n++] = e;
    }
  }

 private:
  bool parse(std::string_view s, Event& e) {
    const std::string_view row = s;
    double t = 0;
    int64_t x = 0, y = 0;
    int p = 0;
    if (!(take(s, t) && take(s, x) && take(s, y) && take(s, p) && at_end(s)))
      lines_.fail(fmt::format("expected `t x y p` (t in seconds), found `{}`", row.substr(0, 80)));
    if (!std::isfinite(t) || std::fabs(t) > 9.2e12)
      lines_.fail(fmt::format("timestamp {} s is out of range", t));
    if (p != 0 && p != 1) lines_.fail(fmt::format("polarity must be 0 or 1, found {}", p));
    const auto t_us = static_cast<int64_t>(std::llround(t * 1e6));
    const Where where{Where::Line, lines_.line_number()};
    if (x < 0 || y < 0 || x > 65535 || y > 65535) return reject_coordinates(x, y, t_us, where);
    e = {t_us, static_cast<uint16_t>(x), static_cast<uint16_t>(y), static_cast<uint8_t>(p)};
    return accept(e, where);
  }

  LineSource lines_;
  std::string pending_;
  bool has_pending_ = false;
};

}  // namespace

std::unique_ptr<EventReader> make_rpg_text_reader(const std::string& path, const ReaderOptions& opts) {
  return std::make_unique<RpgTextReader>(path, opts);
}

}  // namespace edflow::io
