#include "synth/ground_truth.h"

#include <charconv>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

namespace edflow::synth {

static constexpr const char* kHeader = "t_us,x,y,p,vx_pps,vy_pps,kind";

GroundTruthWriter::GroundTruthWriter(const std::string& path) : out_(path) {
  out_.write(std::string(kHeader) + "\n");
}

void GroundTruthWriter::write(std::span<const SynthEvent> events) {
  std::string buf;
  buf.reserve(events.size() * 40);
  for (const SynthEvent& e : events)
    fmt::format_to(std::back_inserter(buf), "{},{},{},{},{:.6g},{:.6g},{}\n", e.ev.t_us, e.ev.x,
                   e.ev.y, int(e.ev.p), e.vx_pps, e.vy_pps, int(e.kind));
  out_.write(buf);
}

void GroundTruthWriter::close() { out_.commit(); }

GroundTruthReader::GroundTruthReader(const std::string& path) : path_(path), in_(path) {
  if (!in_) throw std::runtime_error(fmt::format("{}: cannot open", path));
  std::string header;
  std::getline(in_, header);
  line_ = 1;
  if (header != kHeader)
    throw std::runtime_error(fmt::format("{}:1: not a ground-truth file (header '{}')", path, header));
}

bool GroundTruthReader::next(SynthEvent& out) {
  std::string row;
  if (!std::getline(in_, row)) return false;
  ++line_;
  const char* p = row.data();
  const char* end = p + row.size();
  auto bad = [&] { return std::runtime_error(fmt::format("{}:{}: malformed row", path_, line_)); };
  auto field = [&](auto& v) {
    auto [q, ec] = std::from_chars(p, end, v);
    if (ec != std::errc()) throw bad();
    p = q;
    if (p < end && *p == ',') ++p;
  };
  int64_t t;
  int x, y, pol, kind;
  float vx, vy;
  field(t), field(x), field(y), field(pol), field(vx), field(vy), field(kind);
  if (x < 0 || y < 0 || x > 65535 || y > 65535 || pol < 0 || pol > 1 || kind < 0 || kind > 2)
    throw bad();
  out.ev = Event{t, static_cast<uint16_t>(x), static_cast<uint16_t>(y), static_cast<uint8_t>(pol)};
  out.vx_pps = vx;
  out.vy_pps = vy;
  out.kind = static_cast<EventKind>(kind);
  return true;
}

std::string ground_truth_path_for(const std::string& events_path) {
  std::filesystem::path p(events_path);
  return (p.parent_path() / (p.stem().string() + ".gt.csv")).string();
}

}  // namespace edflow::synth
