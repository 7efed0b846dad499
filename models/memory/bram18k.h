// Mapping of one memory (depth x width bits) onto Xilinx 7-series 18 Kb
// block RAM primitives (RAMB18E1), following the rule the thesis's worked
// examples reveal (§4.3.3, Tables 4.1 and 4.2; tests/memory reproduce both):
//
//  1. The depth is rounded up to a power of two (the address decoder HLS
//     generates uses whole address bits: 43200 words occupy 64 Ki).
//  2. The primitive's aspect ratio is chosen by that depth alone: 16Kx1,
//     8Kx2, 4Kx4, 2Kx9, 1Kx18, and 512x36 for depths <= 512 (simple dual
//     port only, §4.3.3 "512 x 36 in simple dual-port mode"; single and true
//     dual port stop at 1Kx18).
//  3. Primitives = ceil(depth / primitive depth) x ceil(width / primitive
//     width). Choosing the aspect ratio by depth and not by the least count
//     is what makes reshape factor 9 cost 18 primitives, not 16 (Table 4.1).
//
// Utilisation = stored bits / (primitives x 18432): the thesis counts the
// parity bits as capacity (58.59 % for 172800 bits in 16 primitives).
#pragma once
#include <cstdint>
#include <string>

#include "common/param.h"

namespace edflow::memory {

inline constexpr int64_t kBram18kBits = 18432;  // 16 Kb data + 2 Kb parity

// HLS core=RAM_1P / RAM_S2P (one write + one read port) / RAM_T2P (two
// read-write ports): decides which aspect ratios exist and how many
// accesses a cycle a bank takes.
enum class PortMode { Single, SimpleDual, TrueDual };

struct Bram18kShape {
  int64_t depth = 0;  // words per primitive
  int width = 0;      // bits per primitive word
};

struct Bram18kMapping {
  Bram18kShape shape;        // aspect ratio used
  int64_t padded_depth = 0;  // depth rounded up to a power of two
  int64_t rows = 0;          // primitives cascaded in depth
  int64_t cols = 0;          // primitives side by side in width
  int64_t primitives() const { return rows * cols; }
  // Primitives one word access enables (one row of the cascade): the unit of
  // BRAM energy in power/.
  int64_t primitives_per_access() const { return cols; }
  double utilisation(int64_t stored_bits) const {
    return primitives() ? static_cast<double>(stored_bits) / (primitives() * kBram18kBits) : 0.0;
  }
};

int64_t next_pow2(int64_t v);
// Throws std::invalid_argument for a depth or width below 1.
Bram18kMapping map_to_bram18k(int64_t depth, int width, PortMode ports);
// Ports a bank of this mode offers per cycle (1, or 2).
int ports_per_cycle(PortMode ports);

}  // namespace edflow::memory

template <>
struct edflow::EnumNames<edflow::memory::PortMode> {
  static constexpr std::array<const char*, 3> names{"single", "simple_dual", "true_dual"};
};
