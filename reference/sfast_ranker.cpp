#include "reference/sfast_ranker.h"

namespace edflow::ref {

RingRanks rank_ring(const RingValues& ring) {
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

}  // namespace edflow::ref
