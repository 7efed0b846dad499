// Unaligned little- and big-endian loads for the binary decoders (x86 and
// ARM hosts are little-endian; std::byteswap is C++23, so the builtin).
#pragma once
#include <cstdint>
#include <cstring>

namespace edflow::io {

inline uint32_t bswap32(uint32_t v) { return __builtin_bswap32(v); }

inline uint32_t load_be32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return bswap32(v);
}

inline uint32_t load_le32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

inline uint16_t load_le16(const uint8_t* p) {
  uint16_t v;
  std::memcpy(&v, p, 2);
  return v;
}

inline uint64_t load_le64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

}  // namespace edflow::io
