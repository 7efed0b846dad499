#include "reference/efast.h"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

namespace edflow::ref {
namespace {

// Bresenham circles of radius 3 and 4, clockwise from (0, r); a streak is a
// run of consecutive entries, wrapping around.
constexpr std::array<std::pair<int, int>, kEfastInnerCircle> kCircle3{{
    {0, 3}, {1, 3}, {2, 2}, {3, 1}, {3, 0}, {3, -1}, {2, -2}, {1, -3},
    {0, -3}, {-1, -3}, {-2, -2}, {-3, -1}, {-3, 0}, {-3, 1}, {-2, 2}, {-1, 3}}};
constexpr std::array<std::pair<int, int>, kEfastOuterCircle> kCircle4{{
    {0, 4}, {1, 4}, {2, 3}, {3, 2}, {4, 1}, {4, 0}, {4, -1}, {3, -2}, {2, -3}, {1, -4},
    {0, -4}, {-1, -4}, {-2, -3}, {-3, -2}, {-4, -1}, {-4, 0}, {-4, 1}, {-3, 2}, {-2, 3}, {-1, 4}}};
constexpr int kBorder = 4;  // the outer circle's radius

}  // namespace

Efast::Efast(const EfastConfig& cfg) : cfg_(cfg) {
  if (cfg.width <= 2 * kBorder || cfg.height <= 2 * kBorder)
    throw std::invalid_argument("EFAST: sensor too small for the radius-4 circle");
  sae_.assign(size_t(2) * cfg.width * cfg.height, std::numeric_limits<int64_t>::min());
}

// A streak of length L starting at i: min over the streak > max over the
// rest (a tie is no streak, so an untouched SAE never yields a corner).
bool Efast::streak_on(Offsets circle, int x, int y, int pol, int min_len, int max_len) const {
  const int n = static_cast<int>(circle.size());
  std::array<int64_t, 20> t{};
  for (int i = 0; i < n; ++i) t[i] = sae(pol, x + circle[i].first, y + circle[i].second);
  for (int i = 0; i < n; ++i)
    for (int len = min_len; len <= max_len; ++len) {
      int64_t lo = std::numeric_limits<int64_t>::max(), hi = std::numeric_limits<int64_t>::min();
      for (int j = 0; j < len; ++j) lo = std::min(lo, t[(i + j) % n]);
      for (int j = len; j < n; ++j) hi = std::max(hi, t[(i + j) % n]);
      if (lo > hi) return true;
    }
  return false;
}

EfastStep Efast::step(const Event& e) {
  EfastStep r;
  const int x = e.x, y = e.y, pol = e.p ? 1 : 0;
  if (x >= cfg_.width || y >= cfg_.height) return r;
  sae_[(size_t(pol) * cfg_.height + y) * cfg_.width + x] = e.t_us;
  r.written = true;
  if (x < kBorder || x >= cfg_.width - kBorder || y < kBorder || y >= cfg_.height - kBorder) return r;
  r.inner_checked = true;
  r.inner = streak_on(kCircle3, x, y, pol, cfg_.inner_min_streak, cfg_.inner_max_streak);
  r.outer_checked = r.inner;
  r.corner = r.inner && streak_on(kCircle4, x, y, pol, cfg_.outer_min_streak, cfg_.outer_max_streak);
  corners_ += r.corner ? 1 : 0;
  return r;
}

}  // namespace edflow::ref
