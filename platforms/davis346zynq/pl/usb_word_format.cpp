#include "platforms/davis346zynq/pl/usb_word_format.h"

#include <stdexcept>
#include <string>

namespace edflow::davis {

void UsbWordPacker::time_went_back(const Event& e) const {
  throw std::runtime_error("USB packer: the event at " + std::to_string(e.t_us) +
                           " us is before the previous one (wrap " + std::to_string(last_wrap_) +
                           " of 32.768 ms): a wrap count cannot go back");
}

}  // namespace edflow::davis
