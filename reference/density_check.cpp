#include "reference/density_check.h"

namespace edflow::ref {

FlowDecision check_and_combine(const DensityCheckConfig& cfg, uint32_t x, uint32_t y,
                               const std::array<ScaleMatch, 3>& m,
                               const std::array<InitOffset, 3>& init) {
  FlowDecision d;
  bool ok = true;
  for (int s = 0; s < cfg.scales; ++s) {
    const int h = cfg.block[s] / 2 + MatchPatch::kRadius;
    const int cx = static_cast<int>(x >> s) + init[s].dx;
    const int cy = static_cast<int>(y >> s) + init[s].dy;
    d.inside[s] = cx - h >= 0 && cx + h < (cfg.sensor_width >> s) && cy - h >= 0 &&
                  cy + h < (cfg.sensor_height >> s);
    // Outside the sensor the scale counts as 0x7fff, which no limit passes.
    uint32_t sad = d.inside[s] ? m[s].min_sad : kInvalidSad;
    ok = ok && d.inside[s] && sad < static_cast<uint32_t>(cfg.sad_limit[s]) && m[s].found();
  }
  d.valid = ok;
  if (ok)  // 4 OF2 + 2 OF1 + OF0 with every scale
    for (int s = 0; s < cfg.scales; ++s) {
      d.ofx += (1 << s) * m[s].dx();
      d.ofy += (1 << s) * m[s].dy();
    }
  return d;
}

}  // namespace edflow::ref
