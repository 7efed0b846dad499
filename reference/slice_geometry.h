// How big the slice memories of the EDFLOW IPs are, from the sensor they are
// built for. As built (abmofAccel.cpp, sfast.cpp) the arrays are sized for
// the DAVIS346: each side of the scale-0 slice is the sensor side rounded up
// to a power of two (346 x 260 -> 512 x 512; the arrays are [4][512][16]
// words of 32 pixels along y) and the event addresses are 10-bit types,
// one bit wider than the 9 bits a 512-pixel side needs. Re-building the IP
// for another sensor (the "what about 1280x720?" question) sizes the arrays
// and the address width by the same rule; for the DAVIS346 the rule gives
// exactly the as-built numbers, so nothing else changes.
#pragma once
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace edflow::ref {

struct SliceGeometry {
  int x_bits = 9;         // log2 of the scale-0 slice width (512)
  int y_bits = 9;         // log2 of the scale-0 slice height (512)
  int address_bits = 10;  // width of the event address types (X_TYPE, Y_TYPE)

  // The smallest slice of 2^k x 2^k pixels covering the sensor, at least 128
  // per side so that the coarse scale (and SFAST's copy, side >> 2) holds at
  // least one 32-pixel word. Throws std::invalid_argument for a side < 1.
  static SliceGeometry for_sensor(int width, int height) {
    if (width < 1 || height < 1)
      throw std::invalid_argument("sensor size " + std::to_string(width) + "x" +
                                  std::to_string(height) + " has an empty side");
    auto bits = [](int side) {
      return std::bit_width(std::bit_ceil(static_cast<unsigned>(std::max(side, 128)))) - 1;
    };
    SliceGeometry g;
    g.x_bits = bits(width);
    g.y_bits = bits(height);
    g.address_bits = std::max(g.x_bits, g.y_bits) + 1;
    return g;
  }

  int width(int scale = 0) const { return (1 << x_bits) >> scale; }
  int height(int scale = 0) const { return (1 << y_bits) >> scale; }
  // Addresses wrap at address_bits, as the HLS ap_uint types do.
  uint32_t address_mask() const { return (1u << address_bits) - 1u; }
  // 32-pixel words along y in one column of a scale.
  int words_per_column(int scale) const { return height(scale) / 32; }
  // Words of one slice at a scale; at scale 0 this is also the period of the
  // free-running 13-bit spare-slice clear counter (8192 as built).
  int64_t words(int scale) const { return int64_t{width(scale)} * words_per_column(scale); }

  bool operator==(const SliceGeometry&) const = default;
};

// "1280x720" -> {1280, 720}; `what` names the option in the error.
struct SensorSize {
  int width = 0, height = 0;
};
inline SensorSize parse_sensor_size(const std::string& text, const std::string& what) {
  SensorSize s;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &s.width, &s.height, &tail) != 2 || s.width < 1 ||
      s.height < 1)
    throw std::invalid_argument(what + ": '" + text + "' is not WIDTHxHEIGHT, e.g. 1280x720");
  return s;
}

// "--sensor WxH" of run and golden: the assignments that build both IPs for
// that sensor (sfast/abmof.sensor_width/height; the geometry follows).
inline std::vector<std::string> sensor_assignments(const std::string& text, const std::string& what) {
  const SensorSize s = parse_sensor_size(text, what);
  std::vector<std::string> out;
  for (const char* ip : {"sfast", "abmof"}) {
    out.push_back(std::string(ip) + ".sensor_width=" + std::to_string(s.width));
    out.push_back(std::string(ip) + ".sensor_height=" + std::to_string(s.height));
  }
  return out;
}

}  // namespace edflow::ref
