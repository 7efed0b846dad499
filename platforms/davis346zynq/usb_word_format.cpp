#include "platforms/davis346zynq/usb_word_format.h"

#include <stdexcept>
#include <string>

namespace edflow::davis {

UsbWordPacker::Words UsbWordPacker::pack(const Event& e, bool with_result, uint16_t result) {
  Words out;
  auto put = [&out](uint16_t w) { out.w[out.n++] = w; };
  const int64_t wrap = e.t_us >> 15;
  const auto ts = static_cast<uint16_t>(e.t_us & 0x7FFF);
  if (!started_ || wrap != last_wrap_) {
    // Wrap words carry at most 4095 wraps (134 s); longer gaps need several.
    int64_t gap = started_ ? wrap - last_wrap_ : wrap;
    if (gap < 0 || gap > int64_t{0xFFF} * kMaxWrapWords)
      throw std::runtime_error("USB packer: a timestamp gap of " + std::to_string(gap) +
                               " wraps (32.768 ms each) cannot be encoded");
    while (gap > 0) {
      const int64_t step = gap > 0xFFF ? 0xFFF : gap;
      put(static_cast<uint16_t>(0x7000 | step));
      gap -= step;
    }
    last_wrap_ = wrap;
  }
  if (!started_ || ts != last_ts_ || out.n) put(static_cast<uint16_t>(0x8000 | ts));
  last_ts_ = ts;
  if (!started_ || e.y != last_row_) put(static_cast<uint16_t>(0x1000 | (e.y & 0xFFF)));
  last_row_ = e.y;
  out.column = out.n;
  put(static_cast<uint16_t>((e.p ? 0x3000 : 0x2000) | (e.x & 0xFFF)));
  if (with_result) put(static_cast<uint16_t>(0x6000 | (result & 0x7FF)));
  started_ = true;
  return out;
}

UsbWordDecoder::Decoded UsbWordDecoder::feed(uint16_t w) {
  Decoded d;
  if (w & 0x8000) {
    ts_ = w & 0x7FFF;
    return d;
  }
  switch ((w >> 12) & 0x7) {
    case 7: wraps_ += w & 0xFFF; break;
    case 1: row_ = w & 0xFFF; break;
    case 2:
    case 3:
      d.is_event = true;
      d.ev = Event{(wraps_ << 15) | ts_, static_cast<uint16_t>(w & 0xFFF), row_,
                   static_cast<uint8_t>(((w >> 12) & 0x7) == 3)};
      last_ = d.ev;
      break;
    case 6:
      d.is_result = true;
      d.ev = last_;
      d.result = w & 0x7FF;
      break;
    default: ++unknown_;
  }
  return d;
}

}  // namespace edflow::davis
