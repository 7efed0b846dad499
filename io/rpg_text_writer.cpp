// Writes RPG text: a `width height` line when the size is known, then
// `t x y p` with t in seconds printed exactly from integer microseconds
// (six decimals, no floating point), so the reader gets the same t_us back.
#include <fmt/format.h>

#include <cstdlib>

#include "io/formats.h"
#include "io/text_sink.h"

namespace edflow::io {

namespace {

class RpgTextWriter final : public EventWriter {
 public:
  RpgTextWriter(const std::string& path, const StreamInfo& info) : sink_(path) {
    if (info.width > 0 && info.height > 0) sink_.write(fmt::format("{} {}\n", info.width, info.height));
  }
  ~RpgTextWriter() override = default;

  void write(std::span<const Event> events) override {
    buf_.clear();
    for (const Event& e : events) {
      const int64_t mag = std::llabs(e.t_us);
      fmt::format_to(std::back_inserter(buf_), "{}{}.{:06} {} {} {}\n", e.t_us < 0 ? "-" : "", mag / 1000000,
                     mag % 1000000, e.x, e.y, e.p);
    }
    sink_.write({buf_.data(), buf_.size()});
  }
  void close() override { sink_.close(); }

 private:
  TextSink sink_;
  fmt::memory_buffer buf_;
};

}  // namespace

std::unique_ptr<EventWriter> make_rpg_text_writer(const std::string& path, const StreamInfo& info) {
  return std::make_unique<RpgTextWriter>(path, info);
}

}  // namespace edflow::io
