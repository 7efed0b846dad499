// A ScaleMatch found at offset (dx, dy) with a given SAD, in FindStreamMin's
// code layout (y index in bits 5:3, x index in 2:0): what the reference tests
// of the density check and the initial offsets feed in.
#pragma once
#include <cstdint>

#include "reference/find_stream_min.h"

namespace edflow::ref::test {

inline ScaleMatch at(int dx, int dy, uint16_t sad = 10) {
  ScaleMatch m;
  m.min_sad = sad;
  m.code = static_cast<uint8_t>(((dy + 3) << 3) | (dx + 3));
  return m;
}

}  // namespace edflow::ref::test
