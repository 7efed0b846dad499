// The optical flow of a purely rotating pinhole camera (the rotational part
// of the motion field, Longuet-Higgins and Prazdny 1980): with the camera's
// angular velocity w (rad/s) in its own frame (X along image +x, Y along
// image +y, downwards, Z the optical axis), normalised coordinates
// xn = (x - cx) / f, yn = (y - cy) / f, a static scene point moves by
// dP/dt = -w x P, which projects to (px/s)
//   u = f * ( wx*xn*yn - wy*(1 + xn^2) + wz*yn )
//   v = f * ( wx*(1 + yn^2) - wy*xn*yn - wz*xn )
// independent of the point's depth. The one definition both the IMU ground
// truth (metrics/imu_flow.h) and the rotating-camera scene use.
#pragma once
#include <array>

#include "synth/scene.h"

namespace edflow::synth {

struct PinholeIntrinsics {
  double f_px = 0, cx = 0, cy = 0;
};

inline Velocity rotational_flow(const PinholeIntrinsics& k, const std::array<double, 3>& w, double x, double y) {
  const double xn = (x - k.cx) / k.f_px, yn = (y - k.cy) / k.f_px;
  return {k.f_px * (w[0] * xn * yn - w[1] * (1 + xn * xn) + w[2] * yn),
          k.f_px * (w[0] * (1 + yn * yn) - w[1] * xn * yn - w[2] * xn)};
}

}  // namespace edflow::synth
