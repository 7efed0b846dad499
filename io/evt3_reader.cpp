// Prophesee EVT 3.0 (.raw): a `% ` header, then 16-bit little-endian words
// whose top 4 bits give the type (Prophesee, "EVT 3.0 Format"). The decoder
// keeps state: y from EVT_ADDR_Y, a 24-bit time from EVT_TIME_HIGH (bits
// 23..12) and EVT_TIME_LOW (11..0), and a base x and polarity for the
// vector words, which carry a 12- or 8-bit mask of events at base x + i and
// then advance the base. The 24-bit time wraps every 16.777216 s.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <exception>

#include "io/byte_source.h"
#include "io/endian.h"
#include "io/formats.h"
#include "io/prophesee_header.h"
#include "io/reader_base.h"

namespace edflow::io {

namespace {

enum : uint16_t {
  kAddrY = 0x0,
  kAddrX = 0x2,
  kVectBaseX = 0x3,
  kVect12 = 0x4,
  kVect8 = 0x5,
  kTimeLow = 0x6,
  kContinued4 = 0x7,
  kTimeHigh = 0x8,
  kExtTrigger = 0xA,
  kOthers = 0xE,
  kContinued12 = 0xF,
};

class Evt3Reader final : public ReaderBase {
 public:
  Evt3Reader(const std::string& path, const ReaderOptions& opts)
      : ReaderBase(Format::Evt3, path, opts), src_(path) {
    PropheseeHeader h = read_prophesee_header(src_);
    if (!h.encoding.empty() && h.encoding != "evt3")
      src_.fail(0, fmt::format("the header declares '{}', not EVT 3.0", h.encoding));
    set_size_from_file(h.width, h.height);
  }

  void fill(std::span<Event> out, size_t& n) override {
    // A vector word yields up to 12 events: small requests, and what is left
    // of an earlier one, go through a staging buffer. An error while staging
    // waits until the events staged before it are handed out.
    if (out.size() < kMaxPerWord && staged_next_ == staged_ && !staging_error_) {
      staged_ = staged_next_ = 0;
      try {
        decode(staging_, staged_);
      } catch (const FormatError&) {
        staging_error_ = std::current_exception();
      }
    }
    if (staged_next_ < staged_) {
      n = std::min(out.size(), staged_ - staged_next_);
      std::copy_n(staging_.begin() + static_cast<long>(staged_next_), n, out.begin());
      staged_next_ += n;
    } else if (staging_error_) {
      std::rethrow_exception(staging_error_);
    } else {
      decode(out, n);
    }
  }

 private:
  static constexpr size_t kMaxPerWord = 12;

  void decode(std::span<Event> out, size_t& n) {
    while (n + kMaxPerWord <= out.size()) {
      auto buf = src_.peek(2);
      if (buf.size() < 2) {
        if (!buf.empty()) src_.fail(src_.offset(), "truncated: the last word has 1 of its 2 bytes");
        if (!have_time_ && untimed_)
          src_.fail(src_.offset(),
                    fmt::format("no EVT_TIME_HIGH word in the stream: its {} CD events have no "
                                "time base (not EVT 3.0, or the time words are lost?)",
                                untimed_));
        break;
      }
      const size_t words = std::min(buf.size() / 2, (out.size() - n) / kMaxPerWord);
      const uint64_t base = src_.offset();
      for (size_t i = 0; i < words; ++i) word(load_le16(buf.data() + 2 * i), out, n, base + 2 * i);
      src_.consume(words * 2);
    }
  }

  // n advances with every event handed out, so that a FormatError (an
  // event outside the sensor under BadDataPolicy::Stop) leaves it counting
  // the events before it, those of the same vector word included.
  void word(uint16_t w, std::span<Event> out, size_t& n, uint64_t off) {
    const uint16_t payload = w & 0x0FFFu;
    switch (w >> 12) {
      case kAddrY:
        y_ = payload & 0x7FFu;
        have_y_ = true;
        return;
      case kAddrX:
        return emit(out, n, payload & 0x7FFu, (payload >> 11) & 1u, off);
      case kVectBaseX:
        base_x_ = payload & 0x7FFu;
        pol_ = (payload >> 11) & 1u;
        return;
      case kVect12:
        return vector(out, n, payload, 12, off);
      case kVect8:
        return vector(out, n, payload & 0xFFu, 8, off);
      case kTimeLow:
        time_ = epoch_ + (int64_t{high_} << 12) + payload;
        return;
      case kTimeHigh:
        // A drop by more than half the 12-bit range is the 24-bit time wrapping.
        if (have_time_ && payload < high_ && high_ - payload > 2048) epoch_ += int64_t{1} << 24;
        high_ = payload;
        have_time_ = true;
        time_ = epoch_ + (int64_t{high_} << 12);
        return;
      case kExtTrigger:
        ++counts_.triggers;
        ++counts_.skipped_non_dvs;
        return;
      case kContinued4:
      case kOthers:
      case kContinued12:
        ++counts_.skipped_non_dvs;
        return;
      default:
        if (opts_.policy == BadDataPolicy::Stop)
          src_.fail(off,
                    fmt::format("reserved EVT 3.0 word type 0x{:X} (word 0x{:04X}): not an EVT 3.0 stream?",
                                w >> 12, w));
        ++counts_.skipped_invalid;
        return;
    }
  }

  void vector(std::span<Event> out, size_t& n, uint32_t mask, uint16_t width, uint64_t off) {
    for (; mask; mask &= mask - 1)
      emit(out, n, base_x_ + static_cast<uint16_t>(__builtin_ctz(mask)), pol_, off);
    base_x_ = static_cast<uint16_t>(base_x_ + width);
  }

  void emit(std::span<Event> out, size_t& n, uint16_t x, uint8_t p, uint64_t off) {
    // Before the first EVT_TIME_HIGH and EVT_ADDR_Y an event has no time or row.
    if (!have_time_ || !have_y_) [[unlikely]] {
      ++counts_.skipped_invalid;
      untimed_ += !have_time_;
      return;
    }
    const Event e{time_, x, y_, p};
    if (accept(e, {Where::Offset, off})) out[n++] = e;
  }

  ByteSource src_;
  uint64_t untimed_ = 0;  // CD events before the first EVT_TIME_HIGH
  uint16_t y_ = 0, base_x_ = 0, high_ = 0;
  uint8_t pol_ = 0;
  bool have_y_ = false, have_time_ = false;
  int64_t epoch_ = 0, time_ = 0;
  std::array<Event, 4096> staging_{};
  size_t staged_ = 0, staged_next_ = 0;
  std::exception_ptr staging_error_;  // stopped the staging, after staged_ events
};

}  // namespace

std::unique_ptr<EventReader> make_evt3_reader(const std::string& path, const ReaderOptions& opts) {
  return std::make_unique<Evt3Reader>(path, opts);
}

}  // namespace edflow::io
