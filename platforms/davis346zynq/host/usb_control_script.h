// A host-side USB control script: vendor requests the host sends on
// endpoint 0 at simulated times, to read or write the PL's registers (the
// vendor request support added to EP0, thesis §5.3.5). Each line is
//     at <number> <us|ms|s> write <register> <value>
//     at <number> <us|ms|s> read <register>
// with <register> a name of the register map (register_map.h) ("sfast.config",
// "abmof.area_threshold") or an address (0x43C60020); <value> decimal or
// 0x hex, 32 bits. '#' starts a comment. An unknown register name or a
// malformed line is an error naming the file and line; an address that
// holds no register is accepted here and STALLed by the device.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sim/time.h"

namespace edflow::davis {

struct UsbControlRequest {
  sim::Tick at = 0;       // when the host starts the transfer
  bool write = false;
  uint32_t address = 0;
  uint32_t value = 0;     // written value (write)
  std::string text;       // the line as written
  int line = 0;
};

std::vector<UsbControlRequest> parse_usb_control_script(const std::string& text,
                                                        const std::string& origin = "usb control script");
std::vector<UsbControlRequest> load_usb_control_script(const std::string& path);

// The address of "block.register" in the register map, or -1 if none.
int64_t register_address(const std::string& name);

}  // namespace edflow::davis
