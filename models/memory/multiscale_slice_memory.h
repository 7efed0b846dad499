// The EDFLOW multiscale slice memory (§6.4.1): 4 slices (t, t-d1, t-d2 and
// the spare one being cleared) x 3 scales for ABMOF, plus SFAST's own copy of
// the coarse scale: 16 RAMs. As built (DESIGN.md, abmofAccel.cpp) each scale
// is one array [4 slices][X >> s][(Y / 32) >> s] of 128-bit words (32 pixels
// x 4 bits along y), partitioned completely on the slice index (so the four
// slices never share a port) and bound to true dual-port BRAM (RAM_T2P). X
// and Y are the sensor sides rounded up to powers of two (346 x 260 -> the
// as-built 512 x 512 hardware slice).
//
// BRAM18K per slice, from the mapping rule (bram18k.h):
//   scale 0: 8192 x 128 bit -> 8Kx2 primitives, 64   x 4 slices = 256
//   scale 1: 2048 x 128 bit -> 2Kx9, ceil(128/9) = 15 x 4       =  60
//   scale 2:  512 x 128 bit -> 1Kx18 (512x36 needs simple dual port), 8 x 4 = 32
//   SFAST copy: as scale 2                                       =  32
// ABMOF 348 (Table 6.5: 348), SFAST 32 (Table 6.5: 32).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "models/memory/banked_array.h"

namespace edflow::memory {

// The slice RAMs' shape. Plain values: the camera's parameter tree holds the
// parameters (abmof.sensor_*, sfast.sensor_*, abmof.scales, memory.*) and
// fills this where a memory is built (RwSlices, power/design_config.cpp).
struct SliceMemoryConfig {
  int sensor_width = 346;   // pixels along x the ABMOF slices cover
  int sensor_height = 260;  // pixels along y
  // SFAST's copy covers its own sensor (sfast.sensor_*); 0: ABMOF's.
  int sfast_sensor_width = 0, sfast_sensor_height = 0;
  int scales = 3;           // ABMOF scales, each halving x and y (abmof.scales)
  int slices = 4;           // per scale: t, t-d1, t-d2, spare (§6.4.1)
  int bits_per_pixel = 4;   // bits of one pixel count
  int pixels_per_word = 32; // pixels packed along y in one BRAM word (as built 32)
  bool sfast_copy = true;   // SFAST keeps its own copy of the coarse scale (§6.4.1)
  PortMode ports = PortMode::TrueDual;  // as built RAM_T2P
};

struct SliceRam {
  std::string name;  // "abmof.scale0", ..., "sfast.scale2"
  int scale = 0;
  bool sfast = false;
  BankedArray array;
  int64_t words_per_slice() const { return array.bank_depth(); }
  int64_t bram18k() const { return array.bram18k(); }
  int64_t bram18k_per_slice() const { return array.bank_mapping().primitives(); }
  int64_t primitives_per_access() const { return array.bank_mapping().primitives_per_access(); }
};

class MultiscaleSliceMemory {
 public:
  explicit MultiscaleSliceMemory(const SliceMemoryConfig& cfg = {});
  const std::vector<SliceRam>& rams() const { return rams_; }
  // Separate RAM blocks: slices x scales (+ slices for the SFAST copy).
  int64_t ram_blocks() const;
  int64_t abmof_bram18k() const;
  int64_t sfast_bram18k() const;
  const SliceRam& abmof_scale(int s) const { return rams_.at(static_cast<size_t>(s)); }
  const SliceRam* sfast_ram() const;
  // Bits the sensor actually needs: W x H x (1 + 1/4 + ...) x slices x bpp
  // (§6.6 footnote 4: 283 kB for the DAVIS346) against what the BRAMs hold.
  double needed_bits() const;
  // Cycles the dedicated state machine needs to clear one slice of every
  // scale, both ports writing zeros (§6.4.1: "about 4086 cycles" at dual
  // port; the as-built layout gives 8192 words / 2 = 4096 at scale 0).
  int64_t clear_cycles() const;
  const SliceMemoryConfig& config() const { return cfg_; }

 private:
  SliceMemoryConfig cfg_;
  std::vector<SliceRam> rams_;
};

}  // namespace edflow::memory
