// Console scripts (--script, ps_console_script.h) under libFuzzer.
// Promises: a clear std::invalid_argument or entries in time order, each at
// the time its line says.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz/fuzz_input.h"
#include "fuzz/script_time.h"
#include "platforms/davis346zynq/ps/ps_console_script.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto entries = edflow::davis::parse_console_script(text, "fuzz");
    for (size_t i = 0; i < entries.size(); ++i) {
      edflow::fuzz::check_script_time(entries[i].at, entries[i].text);
      if (i > 0 && entries[i].at < entries[i - 1].at) edflow::fuzz::broken("entries out of time order");
    }
  } catch (const std::invalid_argument&) {
    // The clean refusal, naming the line.
  }
  return 0;
}
