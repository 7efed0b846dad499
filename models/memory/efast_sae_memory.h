// The EFAST timestamp surface (Surface of Active Events, §4.2-4.3.3): the
// latest timestamp of every pixel, one surface per polarity. As built
// (EDFLOW_Vivado_prj EFAST_process_data, HLS rwSAEPerfectLoopStream, array
// saeHW): 32-bit timestamps (§4.4.3 "the bit width of the timestamp ... is
// 32 bits"), packed 32 pixels along y into one 1024-bit word, rows of
// row_words words along x, partitioned on the polarity into two RAMs:
//   saeHW[2][ceil(260 / 32) = 9][454] x 1024 bit  ->  2 RAMs of 4086 words
// (the HLS RAM's MEM_SIZE 4086; §4.3.3: 454 because 9 x 455 is the most a
// 12-bit address holds). The MiniZed version of chapter 4 (DAVIS240, one
// polarity, 16 pixels per 512-bit word, 128 rows covered) is the same spec
// with other numbers; it costs the 57 BRAM18K of Table 4.3.
//
// BRAM18K from the mapping rule of bram18k.h (Tables 4.1/4.2): as built
// 4086 -> 4096 words of 1024 bit -> 4Kx4 primitives, 256 per RAM, 512 in
// all. The HLS report of EFAST_process_data says 456 for the whole IP
// (HLS_SYN_MEM), which 2Kx9 or 1Kx18 primitives (228 per RAM) give: for
// words this wide HLS does not follow the depth-first rule that Tables 4.1
// and 4.2 show, so 512 is the rule's figure, 56 above the tool's.
#pragma once
#include <cstdint>

#include "common/param.h"
#include "models/memory/banked_array.h"

namespace edflow::memory {

struct EfastSaeLayout {
  // The surface's extent along x is efast.sae.row_words (at least this),
  // so the width alone changes no RAM.
  Param<int> sensor_width{346, "efast.sensor_width",
                          "pixels along x the timestamp surface covers (its RAM: efast.sae.row_words)",
                          9, 4096, Unit::pixels};
  Param<int> sensor_height{260, "efast.sensor_height", "pixels along y the timestamp surface covers",
                           9, 4096, Unit::pixels, Hw::estimated};
  Param<int> polarities{2, "efast.sae.polarities",
                        "timestamp surfaces, one per polarity (as built 2, partitioned into "
                        "separate RAMs; the MiniZed version of §4.4.3 kept 1)",
                        1, 2, Unit::none, Hw::estimated};
  Param<int> pixels_per_word{32, "efast.sae.pixels_per_word",
                             "pixels packed along y in one SAE word (as built 32: 1024-bit words)",
                             1, 64, Unit::pixels, Hw::estimated};
  Param<int> row_words{454, "efast.sae.row_words",
                       "SAE words per row along x, at least the sensor width (as built 454: "
                       "9 x 454 = 4086 words fit 12 address bits, §4.3.3)",
                       1, 1 << 16, Unit::words, Hw::estimated};
  Param<PortMode> ports{PortMode::TrueDual, "efast.sae.ports",
                        "BRAM port mode of the SAE RAMs (as built: one read port, one read-write "
                        "port)",
                        PortMode::Single, PortMode::TrueDual, Unit::none, Hw::estimated};

  template <class F>
  void visit(F&& f) const {
    f(sensor_width), f(sensor_height), f(polarities), f(pixels_per_word), f(row_words), f(ports);
  }
  // Rules across the fields; throws std::invalid_argument naming them.
  void validate() const;
};

// Timestamp bits per pixel (§4.4.3); the function compares full timestamps,
// so a narrower surface would change its decisions and is not offered.
inline constexpr int kEfastTimestampBits = 32;

// saeHW as an HLS array: [polarity][rows x pixels_per_word][row_words] of
// 32-bit timestamps, partitioned completely on the polarity and reshaped
// cyclically along y by pixels_per_word.
BankedArray efast_sae_array(const EfastSaeLayout& layout);
// Share of the RAMs' primitives the timestamps occupy (as Table 4.1 counts).
double efast_sae_utilisation(const BankedArray& sae);

}  // namespace edflow::memory
