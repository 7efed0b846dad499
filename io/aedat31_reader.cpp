// jAER/libcaer AEDAT 3.1: `#` text header lines up to `#!END-HEADER`, then
// packets, each a 28-byte little-endian header {int16 eventType, int16
// eventSource, int32 eventSize, eventTSOffset, eventTSOverflow,
// eventCapacity, eventNumber, eventValid} and eventCapacity * eventSize
// bytes of events (libcaer events/common.h). Polarity events (type 1) are
// {uint32 data: bit 0 valid, bit 1 polarity, y bits 16..2, x bits 31..17;
// int32 timestamp}; time = eventTSOverflow << 31 | timestamp. libcaer's
// coordinates already have the origin at the top left: no flip here.
#include <fmt/format.h>

#include <algorithm>

#include "io/byte_source.h"
#include "io/detect.h"
#include "io/endian.h"
#include "io/formats.h"
#include "io/jaer_chips.h"
#include "io/reader_base.h"

namespace edflow::io {

namespace {

constexpr size_t kPacketHeader = 28;
enum : int16_t { kPolarity = 1, kFrame = 2, kImu6 = 3, kImu9 = 4 };  // 0: special events (counted as non-DVS)

class Aedat31Reader final : public ReaderBase {
 public:
  Aedat31Reader(const std::string& path, const ReaderOptions& opts)
      : ReaderBase(Format::Aedat31, path, opts), src_(path) {
    std::string line;
    if (!src_.read_line(line, 4096) || !line.starts_with("#!AER-DAT3"))
      src_.fail(
          0, fmt::format("wrong magic: expected '#!AER-DAT3.1', found '{}'", printable(line.substr(0, 16))));
    uint32_t w = 0, h = 0;
    for (;;) {
      if (!src_.read_line(line)) src_.fail(src_.offset(), "truncated: the header has no #!END-HEADER line");
      if (line == "#!END-HEADER") break;
      // "#Source 1: DAVIS346B" names the camera, and so its size.
      if (line.starts_with("#Source ") || line.starts_with("#-Source ")) {
        auto colon = line.find(':');
        std::string name = colon == std::string::npos ? "" : line.substr(colon + 1);
        name.erase(0, name.find_first_not_of(' '));
        if (auto chip = find_jaer_chip(name); chip && info_.chip.empty()) {
          info_.chip = chip->short_name;
          w = chip->width;
          h = chip->height;
        }
      }
    }
    set_size_from_file(w, h);
  }

  void fill(std::span<Event> out, size_t& n) override {
    while (n < out.size()) {
      if (left_ == 0 && !next_packet()) break;
      auto buf = src_.peek(8);
      const size_t records = std::min<size_t>({buf.size() / 8, left_, out.size() - n});
      const uint64_t base = src_.offset();
      for (size_t i = 0; i < records; ++i) {
        const uint8_t* p = buf.data() + 8 * i;
        const uint32_t d = load_le32(p);
        const int64_t t = ts_high_ | static_cast<int64_t>(load_le32(p + 4) & 0x7FFFFFFFu);
        if (!(d & 1u)) {  // marked invalid by the producer
          ++counts_.skipped_invalid;
          continue;
        }
        const Event e{t, static_cast<uint16_t>(d >> 17), static_cast<uint16_t>((d >> 2) & 0x7FFFu),
                      static_cast<uint8_t>((d >> 1) & 1u)};
        if (accept(e, {Where::Offset, base + 8 * i})) out[n++] = e;
      }
      src_.consume(records * 8);
      left_ -= records;
      // The packet's unused capacity, if any, follows its events.
      if (left_ == 0 && spare_ > 0) src_.skip(spare_, "a packet's unused capacity");
    }
  }

 private:
  // Reads packet headers, skipping other packets, until a polarity packet.
  bool next_packet() {
    for (;;) {
      if (src_.remaining() == 0) return false;
      const uint64_t at = src_.offset();
      if (src_.remaining() < kPacketHeader)
        src_.fail(at, fmt::format("truncated: {} bytes left, a packet header needs 28", src_.remaining()));
      uint8_t h[kPacketHeader];
      src_.read_exact(h, kPacketHeader, "a packet header");
      const auto type = static_cast<int16_t>(load_le16(h));
      const auto size = static_cast<int32_t>(load_le32(h + 4));
      const auto overflow = static_cast<int32_t>(load_le32(h + 12));
      const auto capacity = static_cast<int32_t>(load_le32(h + 16));
      const auto number = static_cast<int32_t>(load_le32(h + 20));
      if (size <= 0 || capacity < 0 || number < 0 || number > capacity)
        src_.fail(at, fmt::format("packet header makes no sense: event size {}, capacity {}, number {}", size,
                                  capacity, number));
      const uint64_t bytes = uint64_t(capacity) * uint64_t(size);
      if (bytes > src_.remaining())
        src_.fail(at, fmt::format("packet header says {} bytes of events but only {} remain "
                                  "(truncated file or lying header)",
                                  bytes, src_.remaining()));
      if (type == kPolarity) {
        if (size != 8) src_.fail(at, fmt::format("polarity events of {} bytes (expected 8)", size));
        ts_high_ = static_cast<int64_t>(overflow) << 31;
        left_ = static_cast<size_t>(number);
        spare_ = uint64_t(capacity - number) * 8;
        if (left_ > 0) return true;
        src_.skip(spare_, "an empty packet");
        continue;
      }
      if (type == kFrame)
        counts_.frames += static_cast<uint64_t>(number);
      else if (type == kImu6 || type == kImu9)
        counts_.imu_samples += static_cast<uint64_t>(number);
      counts_.skipped_non_dvs += static_cast<uint64_t>(number);
      src_.skip(bytes, "a packet's events");
    }
  }

  ByteSource src_;
  size_t left_ = 0;      // events left in the current polarity packet
  uint64_t spare_ = 0;   // bytes of unused capacity after them
  int64_t ts_high_ = 0;  // eventTSOverflow << 31
};

}  // namespace

std::unique_ptr<EventReader> make_aedat31_reader(const std::string& path, const ReaderOptions& opts) {
  return std::make_unique<Aedat31Reader>(path, opts);
}

}  // namespace edflow::io
