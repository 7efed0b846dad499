// USB control scripts (--usb-control, usb_control_script.h) under
// libFuzzer. Promises: a clear std::invalid_argument or requests in time
// order, each at the time its line says.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz/fuzz_input.h"
#include "fuzz/script_time.h"
#include "platforms/davis346zynq/host/usb_control_script.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto requests = edflow::davis::parse_usb_control_script(text, "fuzz");
    for (size_t i = 0; i < requests.size(); ++i) {
      edflow::fuzz::check_script_time(requests[i].at, requests[i].text);
      if (i > 0 && requests[i].at < requests[i - 1].at) edflow::fuzz::broken("requests out of time order");
    }
  } catch (const std::invalid_argument&) {
    // The clean refusal, naming the line.
  }
  return 0;
}
