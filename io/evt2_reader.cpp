// Prophesee EVT 2.0 (.raw): a `% ` header, then 32-bit little-endian words,
// type in bits 31..28 (Prophesee, "EVT 2.0 Format"): CD_OFF / CD_ON carry
// the 6 low time bits (27..22), x (21..11) and y (10..0); EVT_TIME_HIGH
// carries time bits 33..6. Events before the first EVT_TIME_HIGH have no
// time base and are counted as invalid.
#include <fmt/format.h>

#include "io/byte_source.h"
#include "io/endian.h"
#include "io/formats.h"
#include "io/prophesee_header.h"
#include "io/reader_base.h"

namespace edflow::io {

namespace {

class Evt2Reader final : public ReaderBase {
 public:
  Evt2Reader(const std::string& path, const ReaderOptions& opts)
      : ReaderBase(Format::Evt2, path, opts), src_(path) {
    PropheseeHeader h = read_prophesee_header(src_);
    if (!h.encoding.empty() && h.encoding != "evt2")
      src_.fail(0, fmt::format("the header declares '{}', not EVT 2.0", h.encoding));
    set_size_from_file(h.width, h.height);
  }

  void fill(std::span<Event> out, size_t& n) override {
    while (n < out.size()) {
      auto buf = src_.peek(4);
      if (buf.size() < 4) {
        if (!buf.empty())
          src_.fail(src_.offset(), fmt::format("truncated: the last word has {} of its 4 bytes", buf.size()));
        if (!have_time_ && untimed_)
          src_.fail(src_.offset(),
                    fmt::format("no EVT_TIME_HIGH word in the stream: its {} CD events have no "
                                "time base (not EVT 2.0, or the time words are lost?)",
                                untimed_));
        break;
      }
      const size_t words = buf.size() / 4;
      const uint64_t base = src_.offset();
      size_t i = 0;
      for (; i < words && n < out.size(); ++i) n = word(load_le32(buf.data() + 4 * i), out, n, base + 4 * i);
      src_.consume(i * 4);
    }
  }

 private:
  size_t word(uint32_t w, std::span<Event> out, size_t n, uint64_t off) {
    switch (w >> 28) {
      case 0x0:
      case 0x1: {
        if (!have_time_) {
          ++counts_.skipped_invalid;
          ++untimed_;
          return n;
        }
        const Event e{epoch_ + (static_cast<int64_t>(high_) << 6) + ((w >> 22) & 0x3F),
                      static_cast<uint16_t>((w >> 11) & 0x7FF), static_cast<uint16_t>(w & 0x7FF),
                      static_cast<uint8_t>(w >> 28)};
        if (accept(e, {Where::Offset, off})) out[n++] = e;
        return n;
      }
      case 0x8: {
        const uint32_t h = w & 0x0FFFFFFF;
        // A drop by more than half the 28-bit range is the time wrapping.
        if (have_time_ && h < high_ && high_ - h > (1u << 27)) epoch_ += int64_t{1} << 34;
        high_ = h;
        have_time_ = true;
        return n;
      }
      case 0xA:
        ++counts_.triggers;
        ++counts_.skipped_non_dvs;
        return n;
      case 0xE:
      case 0xF:
        ++counts_.skipped_non_dvs;
        return n;
      default:
        if (opts_.policy == BadDataPolicy::Stop)
          src_.fail(off,
                    fmt::format("reserved EVT 2.0 word type 0x{:X} (word 0x{:08X}): not an EVT 2.0 stream?",
                                w >> 28, w));
        ++counts_.skipped_invalid;
        return n;
    }
  }

  ByteSource src_;
  uint32_t high_ = 0;
  bool have_time_ = false;
  uint64_t untimed_ = 0;  // CD events before the first EVT_TIME_HIGH
  int64_t epoch_ = 0;
};

}  // namespace

std::unique_ptr<EventReader> make_evt2_reader(const std::string& path, const ReaderOptions& opts) {
  return std::make_unique<Evt2Reader>(path, opts);
}

}  // namespace edflow::io
