// Writes jAER AEDAT 2.0 with the DAVIS (or DVS128) address layout, the
// inverse of the reader: raw x = W-1-x, raw y = H-1-y, timestamps modulo
// 2^32 (the reader unwraps them), so jAER shows the image upright.
#include <fmt/format.h>

#include <vector>

#include "io/binary_sink.h"
#include "io/endian.h"
#include "io/formats.h"
#include "io/jaer_chips.h"

namespace edflow::io {

namespace {

class Aedat2Writer final : public EventWriter {
 public:
  Aedat2Writer(const std::string& path, const StreamInfo& info) : sink_(path) {
    // A stream without a size (CSV, RPG text without its size line) is a DAVIS346 one here.
    auto chip = (info.width == 0 && info.height == 0) ? find_jaer_chip("DAVIS346")
                                                      : jaer_chip_for_size(info.width, info.height);
    if (!chip)
      throw FormatError(path, "",
                        fmt::format("AEDAT 2.0 needs a jAER chip; none has a {}x{} sensor (chips: {})",
                                    info.width, info.height, jaer_chip_names()));
    chip_ = *chip;
    sink_.write(fmt::format(
        "#!AER-DAT2.0\r\n"
        "# This is a raw AE data file created by EDFLOW-VP\r\n"
        "# Data format is int32 address, int32 timestamp (8 bytes total), repeated for each event\r\n"
        "# Timestamps tick is 1 us\r\n"
        "# AEChip: {}\r\n",
        chip_.jaer_class));
  }
  ~Aedat2Writer() override = default;

  void write(std::span<const Event> events) override {
    buf_.resize(events.size() * 2);
    uint32_t* w = buf_.data();
    for (const Event& e : events) {
      if (e.x >= chip_.width || e.y >= chip_.height)
        throw FormatError(sink_.path(), fmt::format("event {}", index_),
                          fmt::format("x={} y={} is outside the {} sensor ({}x{})", e.x, e.y,
                                      chip_.short_name, chip_.width, chip_.height));
      const uint32_t rx = chip_.width - 1u - e.x, ry = chip_.height - 1u - e.y;
      uint32_t addr = chip_.layout == AddressLayout::Davis ? (ry << 22) | (rx << 12) | (uint32_t{e.p} << 11)
                                                           : (ry << 8) | (rx << 1) | (e.p ? 0u : 1u);
      *w++ = bswap32(addr);
      *w++ = bswap32(static_cast<uint32_t>(e.t_us));
      ++index_;
    }
    sink_.write(buf_.data(), events.size() * 8);
  }
  void close() override { sink_.close(); }

 private:
  BinarySink sink_;
  JaerChip chip_{};
  std::vector<uint32_t> buf_;
  uint64_t index_ = 0;
};

}  // namespace

std::unique_ptr<EventWriter> make_aedat2_writer(const std::string& path, const StreamInfo& info) {
  return std::make_unique<Aedat2Writer>(path, info);
}

}  // namespace edflow::io
