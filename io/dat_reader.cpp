// Prophesee DAT: `% ` header lines (`% Width`, `% Height`, `% Version 2`),
// then two bytes: event type (0x0C CD, 0x00 generic 2D, 0x0E trigger) and
// event size (8); then 8-byte little-endian records {uint32 t in us, uint32
// x bits 13..0, y bits 27..14, polarity bits 31..28} (Prophesee, "DAT File
// Format"). The 32-bit time is unwrapped.
#include <fmt/format.h>

#include "io/byte_source.h"
#include "io/endian.h"
#include "io/formats.h"
#include "io/prophesee_header.h"
#include "io/reader_base.h"

namespace edflow::io {

namespace {

class DatReader final : public ReaderBase {
 public:
  DatReader(const std::string& path, const ReaderOptions& opts)
      : ReaderBase(Format::Dat, path, opts), src_(path) {
    PropheseeHeader h = read_prophesee_header(src_);
    if (!h.encoding.empty() && h.encoding != "dat")
      src_.fail(0, fmt::format("the header declares '{}', not DAT", h.encoding));
    set_size_from_file(h.width, h.height);
    uint8_t ts[2];
    const uint64_t at = src_.offset();
    src_.read_exact(ts, 2, "the event type and size bytes");
    if (ts[0] == 0x0E)
      trigger_file_ = true;
    else if (ts[0] != 0x0C && ts[0] != 0x00)
      src_.fail(at, fmt::format("event type 0x{:02X} is not CD (0x0C), 2D (0x00) or trigger (0x0E)", ts[0]));
    if (ts[1] != 8) src_.fail(at + 1, fmt::format("event size {} (only 8-byte events are defined)", ts[1]));
  }

  void fill(std::span<Event> out, size_t& n) override {
    while (n < out.size()) {
      auto buf = src_.peek(8);
      if (buf.size() < 8) {
        if (!buf.empty())
          src_.fail(src_.offset(),
                    fmt::format("truncated: the last record has {} of its 8 bytes", buf.size()));
        break;
      }
      const size_t records = buf.size() / 8;
      const uint64_t base = src_.offset();
      size_t i = 0;
      for (; i < records && n < out.size(); ++i) {
        const uint8_t* p = buf.data() + 8 * i;
        const uint32_t t = load_le32(p), d = load_le32(p + 4);
        if (t < last_raw_ && last_raw_ - t > 0x80000000u) epoch_ += int64_t{1} << 32;
        last_raw_ = t;
        if (trigger_file_) {
          ++counts_.triggers;
          ++counts_.skipped_non_dvs;
          continue;
        }
        const uint32_t pol = d >> 28;
        if (pol > 1) {
          if (opts_.policy == BadDataPolicy::Stop)
            src_.fail(base + 8 * i, fmt::format("polarity field {} (expected 0 or 1)", pol));
          ++counts_.skipped_invalid;
          continue;
        }
        const Event e{epoch_ + t, static_cast<uint16_t>(d & 0x3FFF),
                      static_cast<uint16_t>((d >> 14) & 0x3FFF), static_cast<uint8_t>(pol)};
        if (accept(e, {Where::Offset, base + 8 * i})) out[n++] = e;
      }
      src_.consume(i * 8);
    }
  }

 private:
  ByteSource src_;
  bool trigger_file_ = false;
  uint32_t last_raw_ = 0;
  int64_t epoch_ = 0;
};

}  // namespace

std::unique_ptr<EventReader> make_dat_reader(const std::string& path, const ReaderOptions& opts) {
  return std::make_unique<DatReader>(path, opts);
}

}  // namespace edflow::io
