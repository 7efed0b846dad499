// The `% `-line text header of Prophesee files (EVT 2.0/3.0 .raw and .dat):
// the sensor size and the declared encoding, from whichever of the keys a
// file carries (`% geometry WxH`, `% format EVT3;height=H;width=W`,
// `% Width W` / `% Height H`, `% evt 3.0`). The header ends at `% end` or at
// the first byte that is not '%'.
#pragma once
#include <cstdint>
#include <string>

#include "io/byte_source.h"

namespace edflow::io {

struct PropheseeHeader {
  uint32_t width = 0, height = 0;
  std::string encoding;  // "evt2", "evt3", "dat" or "" when not stated
  int dat_version = 0;   // "% Version N" (DAT)
  // "% plugin_name" or "% sensor_generation": the size when no key gives
  // it (io/prophesee_sensors.h).
  std::string sensor_name;
};

// Reads the header lines from the start of src and leaves src at the data.
PropheseeHeader read_prophesee_header(ByteSource& src);

}  // namespace edflow::io
