// The turn of a camera rotating at a constant angular velocity w (rad/s,
// its own frame: synth/rotational_flow.h's axes) for t seconds:
// R = exp([w]x t), by Rodrigues' formula
//   R = I + sin(th) K + (1 - cos(th)) K^2,  th = |w| t, K = [w / |w|]x.
// The one definition both the rotating-camera scene (which integrates its
// orientation from it) and the IMU flow test (which projects scene points
// through it, to check the flow equations) use.
#pragma once
#include <array>
#include <cmath>

namespace edflow::synth {

using Mat3 = std::array<std::array<double, 3>, 3>;

inline Mat3 turn(const std::array<double, 3>& w, double t) {
  Mat3 r{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  const double n = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]), th = n * t;
  if (th == 0) return r;
  const double k[3] = {w[0] / n, w[1] / n, w[2] / n};
  const double K[3][3] = {{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double kk = 0;
      for (int m = 0; m < 3; ++m) kk += K[i][m] * K[m][j];
      r[i][j] += std::sin(th) * K[i][j] + (1 - std::cos(th)) * kk;
    }
  return r;
}

}  // namespace edflow::synth
