// Writes Prophesee EVT 3.0: a `% ` header with the geometry, then 16-bit
// words. Time words only when the time changes, EVT_ADDR_Y only when the row
// changes; runs of events with the same time, row and polarity within 12
// columns become one VECT_BASE_X + VECT_12 pair, as a sensor would send.
// TIME_HIGH words are repeated across long silences so that the 24-bit time
// never jumps by more than half its range between two of them (the reader
// could not tell such a jump from a wrap).
#include <fmt/format.h>

#include <vector>

#include "io/binary_sink.h"
#include "io/formats.h"

namespace edflow::io {

namespace {

class Evt3Writer final : public EventWriter {
 public:
  Evt3Writer(const std::string& path, const StreamInfo& info) : sink_(path) {
    sink_.write(
        fmt::format("% evt 3.0\n% format EVT3;height={};width={}\n% geometry {}x{}\n"
                    "% generator EDFLOW-VP\n% end\n",
                    info.height, info.width, info.width, info.height));
  }
  ~Evt3Writer() override = default;

  void write(std::span<const Event> events) override {
    words_.clear();
    for (size_t i = 0; i < events.size();) {
      const Event& e = events[i];
      if (e.t_us < 0 || e.t_us < last_t_)
        throw FormatError(sink_.path(), fmt::format("event {}", index_ + i),
                          e.t_us < 0 ? "EVT 3.0 cannot hold negative timestamps" : "timestamps go backwards");
      if (e.x > 2047 || e.y > 2047)
        throw FormatError(sink_.path(), fmt::format("event {}", index_ + i),
                          "EVT 3.0 holds coordinates up to 2047");
      time(e.t_us);
      if (!have_y_ || e.y != y_) {
        words_.push_back(static_cast<uint16_t>(e.y));  // EVT_ADDR_Y, system type 0
        y_ = e.y;
        have_y_ = true;
      }
      // A run: same time, row, polarity; x increasing within 12 columns.
      size_t j = i + 1;
      uint16_t mask = 1;
      while (j < events.size() && events[j].t_us == e.t_us && events[j].y == e.y && events[j].p == e.p &&
             events[j].x > events[j - 1].x && events[j].x - e.x < 12) {
        mask = static_cast<uint16_t>(mask | (1u << (events[j].x - e.x)));
        ++j;
      }
      const uint16_t pol = static_cast<uint16_t>(e.p ? 0x800 : 0);
      if (j - i >= 2) {
        words_.push_back(static_cast<uint16_t>(0x3000 | pol | e.x));  // VECT_BASE_X
        words_.push_back(static_cast<uint16_t>(0x4000 | mask));       // VECT_12
      } else {
        words_.push_back(static_cast<uint16_t>(0x2000 | pol | e.x));  // EVT_ADDR_X
      }
      i = j;
    }
    index_ += events.size();
    sink_.write(words_.data(), words_.size() * 2);
  }
  void close() override { sink_.close(); }

 private:
  void time(int64_t t) {
    if (have_t_ && t == last_t_) return;
    const int64_t high = t >> 12;
    if (!have_t_ || high != last_t_ >> 12) {
      // Steps of 2047 TIME_HIGH units (8.4 s), under half the range, across a long gap.
      for (int64_t h = have_t_ ? (last_t_ >> 12) + 2047 : high; h < high; h += 2047)
        words_.push_back(static_cast<uint16_t>(0x8000 | (h & 0xFFF)));
      words_.push_back(static_cast<uint16_t>(0x8000 | (high & 0xFFF)));
    }
    words_.push_back(static_cast<uint16_t>(0x6000 | (t & 0xFFF)));
    last_t_ = t;
    have_t_ = true;
  }

  BinarySink sink_;
  std::vector<uint16_t> words_;
  int64_t last_t_ = 0;
  bool have_t_ = false, have_y_ = false;
  uint16_t y_ = 0;
  uint64_t index_ = 0;
};

}  // namespace

std::unique_ptr<EventWriter> make_evt3_writer(const std::string& path, const StreamInfo& info) {
  return std::make_unique<Evt3Writer>(path, info);
}

}  // namespace edflow::io
