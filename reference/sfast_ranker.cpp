#include "reference/sfast_ranker.h"

namespace edflow::ref {

RingRanks rank_ring_simple(const RingValues& ring) {
  RingRanks r;
  r.size = ring.size;
  std::array<uint8_t, kMaxRingSize> seen{};  // how often each rank was taken (accessCntIdx)
  for (int j = 0; j < ring.size; ++j) {
    uint8_t smaller = 0;
    for (int i = 0; i < ring.size; ++i) smaller += ring.v[i] < ring.v[j];
    r.rank[j] = smaller;
    r.sorted[smaller + seen[smaller]] = ring.v[j];
    ++seen[smaller];
  }
  return r;
}

RingRanks rank_ring(const RingValues& ring) {
  // The counts are 4 bits (the slice saturates at 15) and a ring has at most
  // 12 pixels, so a count per value, and any sum of counts, fits a nibble:
  // nibble u of `hist` is how many pixels hold u.
  const int n = ring.size;
  uint8_t all = 0;
  uint64_t hist = 0;
  for (int i = 0; i < n; ++i) {
    all |= ring.v[i];
    hist += uint64_t{1} << (4 * (ring.v[i] & 15u));
  }
  if ((all & 0xf0u) != 0) return rank_ring_simple(ring);
  // Times 0x11..1 each nibble u becomes the count of values <= u (no carry:
  // every partial sum <= 12); shifted one nibble up, of values < u: the rank.
  const uint64_t below = (hist * 0x1111111111111111ull) << 4;
  RingRanks r;
  r.size = ring.size;
  uint64_t seen = 0;  // accessCntIdx, one nibble per value (= per rank)
  for (int j = 0; j < n; ++j) {
    const unsigned shift = 4u * ring.v[j];
    const auto rank = static_cast<uint8_t>((below >> shift) & 15u);
    const auto before = static_cast<uint8_t>((seen >> shift) & 15u);
    seen += uint64_t{1} << shift;
    r.rank[j] = rank;
    r.sorted[rank + before] = ring.v[j];
  }
  return r;
}

}  // namespace edflow::ref
