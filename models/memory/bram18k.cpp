#include "models/memory/bram18k.h"

#include <array>
#include <stdexcept>

namespace edflow::memory {

int64_t next_pow2(int64_t v) {
  int64_t p = 1;
  while (p < v) p <<= 1;
  return p;
}

int ports_per_cycle(PortMode ports) { return ports == PortMode::Single ? 1 : 2; }

Bram18kMapping map_to_bram18k(int64_t depth, int width, PortMode ports) {
  if (depth < 1 || width < 1)
    throw std::invalid_argument("BRAM mapping: depth and width must be at least 1 (got " +
                                std::to_string(depth) + " x " + std::to_string(width) + ")");
  // RAMB18E1 aspect ratios, deepest first (UG473 Table 1-7; §4.3.3).
  static constexpr std::array<Bram18kShape, 6> kShapes{
      {{16384, 1}, {8192, 2}, {4096, 4}, {2048, 9}, {1024, 18}, {512, 36}}};
  Bram18kMapping m;
  m.padded_depth = next_pow2(depth);
  const size_t last = ports == PortMode::SimpleDual ? kShapes.size() - 1 : kShapes.size() - 2;
  m.shape = kShapes[last];
  for (size_t i = 0; i <= last; ++i)
    if (kShapes[i].depth <= m.padded_depth) {
      m.shape = kShapes[i];
      break;
    }
  m.rows = (m.padded_depth + m.shape.depth - 1) / m.shape.depth;
  m.cols = (width + m.shape.width - 1) / m.shape.width;
  return m;
}

}  // namespace edflow::memory
