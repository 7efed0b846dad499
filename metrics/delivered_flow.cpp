#include "metrics/delivered_flow.h"

#include <fmt/format.h>

#include <charconv>
#include <vector>

namespace edflow::metrics {

void DeliveredFlow::delivered(const Event& e, std::optional<bool> corner, uint16_t word,
                              std::optional<synth::Velocity> gt) {
  ++delivered_;
  if (!corner) corners_known_ = false;
  const AbmofWord w = decode_abmof_word(word);
  on_event(e, corner.value_or(false), w.rotation);
  if (!w.valid) return;
  // The camera sends no slice times: the interval is the slice clock's.
  if (const auto dt = clock().match_interval_s()) on_vector(e, corner.value_or(false), w.ofx, w.ofy, *dt, gt);
}

namespace {

// Splits a CSV line into its fields (no quoting in these files).
std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  for (size_t at = 0;;) {
    const size_t comma = line.find(',', at);
    out.push_back(line.substr(at, comma == std::string_view::npos ? std::string_view::npos : comma - at));
    if (comma == std::string_view::npos) return out;
    at = comma + 1;
  }
}

template <class T>
T number(const io::LineSource& src, std::string_view f, const char* column) {
  T v{};
  auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc() || p != f.data() + f.size())
    src.fail(fmt::format("column {}: cannot read '{}' as a number", column, f));
  return v;
}

std::optional<uint16_t> word_field(const io::LineSource& src, std::string_view f) {
  if (f.empty()) return std::nullopt;
  const auto w = number<unsigned>(src, f, "abmof_word");
  if (w > 0x7FF) src.fail(fmt::format("abmof_word {} is not an 11-bit word", w));
  return static_cast<uint16_t>(w);
}

void expect_header(io::LineSource& src, std::string_view header) {
  std::string_view line;
  if (!src.next(line) || std::string(line) + "\n" != header)
    src.fail(fmt::format("expected the header '{}'", header.substr(0, header.size() - 1)));
}

}  // namespace

RowsFile::RowsFile(const std::string& path) : src_(path) {
  expect_header(src_, "i,sfast_corner,abmof_word,rotation,valid,ofx,ofy\n");
}

bool RowsFile::next(DeliveredRow& out) {
  std::string_view line;
  if (!src_.next(line)) return false;
  const auto f = fields(line);
  if (f.size() != 7) src_.fail(fmt::format("{} columns, the rows layout has 7", f.size()));
  out.index = number<uint64_t>(src_, f[0], "i");
  out.corner = number<int>(src_, f[1], "sfast_corner") != 0;
  out.word = word_field(src_, f[2]);
  if (last_ && out.index <= *last_)
    src_.fail(fmt::format("event index {} does not follow {}", out.index, *last_));
  last_ = out.index;
  return true;
}

HostFlowFile::HostFlowFile(const std::string& path) : src_(path) { expect_header(src_, kHostFlowHeader); }

bool HostFlowFile::next(HostRow& out) {
  std::string_view line;
  if (!src_.next(line)) return false;
  const auto f = fields(line);
  if (f.size() != 5) src_.fail(fmt::format("{} columns, the host flow layout has 5", f.size()));
  out.ev = Event{number<int64_t>(src_, f[0], "t_us"), number<uint16_t>(src_, f[1], "x"),
                 number<uint16_t>(src_, f[2], "y"), number<uint8_t>(src_, f[3], "p")};
  out.word = word_field(src_, f[4]);
  return true;
}

}  // namespace edflow::metrics
