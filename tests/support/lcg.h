// A small generator of uneven gaps for the timed FIFO tests: the same
// sequence on every run and every platform (std:: distributions are not).
#pragma once
#include <cstdint>

namespace edflow::test {

struct Lcg {
  uint64_t s;
  uint64_t next(uint64_t n) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return (s >> 33) % n;
  }
};

}  // namespace edflow::test
