// Writers for Prophesee EVT 2.0 and DAT, the inverses of their readers
// (EVT 3.0 has its own file: its encoder keeps more state).
#include <fmt/format.h>

#include <vector>

#include "io/binary_sink.h"
#include "io/formats.h"

namespace edflow::io {

namespace {

void check(const BinarySink& sink, const Event& e, uint64_t index, int64_t last_t, uint16_t max_xy) {
  if (e.t_us < 0) throw FormatError(sink.path(), fmt::format("event {}", index), "negative timestamp");
  if (e.t_us < last_t)
    throw FormatError(sink.path(), fmt::format("event {}", index), "timestamps go backwards");
  if (e.x > max_xy || e.y > max_xy)
    throw FormatError(sink.path(), fmt::format("event {}", index),
                      fmt::format("coordinates above {}", max_xy));
}

class Evt2Writer final : public EventWriter {
 public:
  Evt2Writer(const std::string& path, const StreamInfo& info) : sink_(path) {
    sink_.write(fmt::format("% evt 2.0\n% format EVT2;height={};width={}\n% geometry {}x{}\n% end\n",
                            info.height, info.width, info.width, info.height));
  }
  void write(std::span<const Event> events) override {
    words_.clear();
    for (const Event& e : events) {
      check(sink_, e, index_++, last_t_, 2047);
      const auto high = static_cast<uint32_t>((e.t_us >> 6) & 0x0FFFFFFF);
      if (!have_high_ || high != last_high_) {
        words_.push_back(0x80000000u | high);  // EVT_TIME_HIGH
        last_high_ = high;
        have_high_ = true;
      }
      words_.push_back((uint32_t{e.p} << 28) | (static_cast<uint32_t>(e.t_us & 0x3F) << 22) |
                       (uint32_t{e.x} << 11) | e.y);
      last_t_ = e.t_us;
    }
    sink_.write(words_.data(), words_.size() * 4);
  }
  void close() override { sink_.close(); }

 private:
  BinarySink sink_;
  std::vector<uint32_t> words_;
  uint32_t last_high_ = 0;
  bool have_high_ = false;
  int64_t last_t_ = 0;
  uint64_t index_ = 0;
};

class DatWriter final : public EventWriter {
 public:
  DatWriter(const std::string& path, const StreamInfo& info) : sink_(path) {
    sink_.write(fmt::format("% Data file containing CD events\n% Version 2\n% Width {}\n% Height {}\n",
                            info.width, info.height));
    sink_.write("\x0C\x08");  // CD events of 8 bytes
  }
  void write(std::span<const Event> events) override {
    words_.clear();
    for (const Event& e : events) {
      check(sink_, e, index_++, last_t_, 0x3FFF);
      words_.push_back(static_cast<uint32_t>(e.t_us));
      words_.push_back((uint32_t{e.p} << 28) | (uint32_t{e.y} << 14) | e.x);
      last_t_ = e.t_us;
    }
    sink_.write(words_.data(), words_.size() * 4);
  }
  void close() override { sink_.close(); }

 private:
  BinarySink sink_;
  std::vector<uint32_t> words_;
  int64_t last_t_ = 0;
  uint64_t index_ = 0;
};

}  // namespace

std::unique_ptr<EventWriter> make_evt2_writer(const std::string& path, const StreamInfo& info) {
  return std::make_unique<Evt2Writer>(path, info);
}

std::unique_ptr<EventWriter> make_dat_writer(const std::string& path, const StreamInfo& info) {
  return std::make_unique<DatWriter>(path, info);
}

}  // namespace edflow::io
