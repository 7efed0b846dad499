// jAER AEDAT 2.0: `#` header lines (the first `#!AER-DAT2.0`, LF or CRLF),
// then 8-byte big-endian records {uint32 address, uint32 timestamp in us}.
// The chip named by `# AEChip:` decides the address layout and the size;
// jAER's raw x and y run the other way: x = W-1-rawX, y = H-1-rawY.

#include <fmt/format.h>

#include "io/byte_source.h"
#include "io/detect.h"
#include "io/endian.h"
#include "io/formats.h"
#include "io/imu_buffer.h"
#include "io/jaer_chips.h"
#include "io/jaer_imu.h"
#include "io/reader_base.h"

namespace edflow::io {

namespace {

class Aedat2Reader final : public ReaderBase {
 public:
  Aedat2Reader(const std::string& path, const ReaderOptions& opts)
      : ReaderBase(Format::Aedat2, path, opts), src_(path), imu_(opts.imu_full_scale) {
    read_header();
  }

  size_t read(std::span<Event> out) override {
    size_t n = 0;
    while (n < out.size()) {
      auto buf = src_.peek(8);
      if (buf.size() < 8) {
        if (!buf.empty())
          src_.fail(src_.offset(),
                    fmt::format("truncated: the last record has {} of its 8 bytes", buf.size()));
        break;
      }
      size_t records = buf.size() / 8, i = 0;
      const uint64_t base = src_.offset();
      if (chip_.layout == AddressLayout::Davis)
        i = decode<AddressLayout::Davis>(buf.data(), records, out, n, base);
      else
        i = decode<AddressLayout::Dvs128>(buf.data(), records, out, n, base);
      src_.consume(i * 8);
    }
    counts_.events += n;
    return n;
  }

  size_t take_imu(std::vector<ImuSample>& out) override { return imu_samples_.take(out); }

 private:
  // One of the 7 words of a jAER IMU sample (io/jaer_imu.h).
  void imu_word(uint32_t addr, uint32_t ts) {
    if (auto s = imu_.feed(addr, static_cast<int64_t>(wrap_ + ts))) {
      ++counts_.imu_samples;
      if (opts_.collect_imu) imu_samples_.push(*s);
    }
  }

  // Decodes records until out is full; returns how many records it used.
  template <AddressLayout L>
  size_t decode(const uint8_t* p, size_t records, std::span<Event> out, size_t& n, uint64_t base) {
    const uint32_t w1 = info_.width - 1u, h1 = info_.height - 1u;
    size_t i = 0;
    for (; i < records && n < out.size(); ++i, p += 8) {
      const uint32_t addr = load_be32(p), ts = load_be32(p + 4);
      // A drop of more than half the range is the 32-bit counter wrapping;
      // anything smaller is a real step back, for accept() to judge.
      if (ts < last_raw_ts_ && last_raw_ts_ - ts > 0x80000000u) wrap_ += uint64_t{1} << 32;
      last_raw_ts_ = ts;
      uint32_t rx, ry, pol;
      if constexpr (L == AddressLayout::Davis) {
        if (is_jaer_imu_word(addr)) imu_word(addr, ts);
        if (addr & 0x80000400u) {  // APS/IMU readout (bit 31) or special event (bit 10)
          ++counts_.skipped_non_dvs;
          continue;
        }
        ry = (addr >> 22) & 0x1FFu;
        rx = (addr >> 12) & 0x3FFu;
        pol = (addr >> 11) & 1u;
      } else {
        if (addr & 0x8000u) {  // special (external) event
          ++counts_.skipped_non_dvs;
          continue;
        }
        ry = (addr >> 8) & 0x7Fu;
        rx = (addr >> 1) & 0x7Fu;
        pol = (addr & 1u) ^ 1u;  // DVS128: bit 0 set means OFF
      }
      const int64_t t = static_cast<int64_t>(wrap_ + ts);
      if (rx > w1 || ry > h1) {
        reject_coordinates(rx, ry, t, {Where::Offset, base + i * 8}, "raw ");
        continue;
      }
      Event e{t, static_cast<uint16_t>(w1 - rx), static_cast<uint16_t>(h1 - ry), static_cast<uint8_t>(pol)};
      if (accept(e, {Where::Offset, base + i * 8})) out[n++] = e;
    }
    return i;
  }

  void read_header() {
    std::string line;
    if (!src_.read_line(line, 4096) || !line.starts_with("#!AER-DAT2.0"))
      src_.fail(
          0, fmt::format("wrong magic: expected '#!AER-DAT2.0', found '{}'", printable(line.substr(0, 16))));
    std::string chip_name;
    for (;;) {
      if (!src_.next_is_text_line('#')) break;
      src_.read_line(line);
      if (auto at = line.find("AEChip:"); at != std::string::npos) {
        chip_name = line.substr(at + 7);
        chip_name.erase(0, chip_name.find_first_not_of(' '));
      }
    }
    if (opts_.chip) chip_name = *opts_.chip;
    auto chip = find_jaer_chip(chip_name);
    if (!chip && !(opts_.width && opts_.height))
      src_.fail(0, fmt::format("unknown chip '{}' (known: {}); give the chip or the sensor size", chip_name,
                               jaer_chip_names()));
    chip_ = chip.value_or(JaerChip{"", "", 0, 0, AddressLayout::Davis});
    info_.chip = chip ? chip->short_name : chip_name;
    set_size_from_file(chip_.width, chip_.height);
  }

  ByteSource src_;
  JaerChip chip_{};
  uint32_t last_raw_ts_ = 0;
  uint64_t wrap_ = 0;
  JaerImuAssembler imu_;
  ImuBuffer imu_samples_;
};

}  // namespace

std::unique_ptr<EventReader> make_aedat2_reader(const std::string& path, const ReaderOptions& opts) {
  return std::make_unique<Aedat2Reader>(path, opts);
}

}  // namespace edflow::io
