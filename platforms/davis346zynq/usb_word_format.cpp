#include "platforms/davis346zynq/usb_word_format.h"

#include <stdexcept>
#include <string>

namespace edflow::davis {

void UsbWordPacker::gap_too_long(int64_t gap) {
  throw std::runtime_error("USB packer: a timestamp gap of " + std::to_string(gap) +
                           " wraps (32.768 ms each) cannot be encoded");
}

}  // namespace edflow::davis
