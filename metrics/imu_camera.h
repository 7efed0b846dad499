// The camera model that turns gyro readings into optical flow (IMU ground
// truth, DVSFLOW16): intrinsics (focal length from lens and pixel pitch, or
// in pixels from a calibration; principal point), the gyro's scale and
// bias, and which IMU axis, with which sign, is each camera axis. Every
// value is a parameter (STYLE.md 6) set by name ("imu.lens_mm=6"); the
// defaults per camera model and file format, and their sources, are in
// docs/accuracy.md ("IMU ground truth").
//
// Camera frame: X along the events' +x, Y along +y (image rows downwards),
// Z = X x Y the optical axis into the scene. The camera's angular velocity
// w = (wx, wy, wz) in that frame: wx > 0 tilts the view up, wy > 0 pans it
// right, wz > 0 rolls it clockwise as the camera sees it.
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "common/imu_sample.h"
#include "common/param.h"
#include "synth/rotational_flow.h"

namespace edflow::metrics {

struct ImuCameraConfig {
  Param<double> lens_mm{4.5, "imu.lens_mm", "lens focal length, mm (the focal length in px is lens_mm / pixel_um)",
                        0.1, 1000};
  Param<double> pixel_um{18.5, "imu.pixel_um", "pixel pitch, um (DAVIS240 and DAVIS346: 18.5)", 1, 100};
  Param<double> focal_px{0, "imu.focal_px", "focal length in px from a calibration; 0: lens_mm / pixel_um",
                         0, 1e6};
  Param<double> cx{-1, "imu.cx", "principal point x, px; -1: the sensor's centre (width - 1) / 2", -1, 1e5};
  Param<double> cy{-1, "imu.cy", "principal point y, px; -1: the sensor's centre (height - 1) / 2", -1, 1e5};
  // Signed 1-based IMU axis for each camera axis: 1 = +x of the file, -1 =
  // -x, 2 = +y, ... (docs/accuracy.md: the defaults of each camera model).
  Param<int> axis_x{1, "imu.axis_x", "IMU axis (+-1..3) giving the camera's tilt rate wx", -3, 3};
  Param<int> axis_y{2, "imu.axis_y", "IMU axis (+-1..3) giving the camera's pan rate wy", -3, 3};
  Param<int> axis_z{3, "imu.axis_z", "IMU axis (+-1..3) giving the camera's roll rate wz", -3, 3};
  Param<double> gyro_scale{1, "imu.gyro_scale", "factor on the file's gyro readings (a wrong full scale)",
                           0.01, 100};
  Param<double> bias_x{0, "imu.bias_x_dps", "gyro bias of the file's x axis, deg/s (subtracted)", -1000, 1000};
  Param<double> bias_y{0, "imu.bias_y_dps", "gyro bias of the file's y axis, deg/s", -1000, 1000};
  Param<double> bias_z{0, "imu.bias_z_dps", "gyro bias of the file's z axis, deg/s", -1000, 1000};
  Param<int64_t> still_us{0, "imu.still_us",
                          "bias from the mean gyro over the file's first N us (camera still); 0: the "
                          "bias_* values", 0, int64_t{1} << 40};
  Param<int64_t> offset_us{0, "imu.offset_us", "IMU time minus event time, us (a known delay)",
                           -(int64_t{1} << 40), int64_t{1} << 40};

  template <class F>
  void visit(F&& f) const {
    f(lens_mm), f(pixel_um), f(focal_px), f(cx), f(cy), f(axis_x), f(axis_y), f(axis_z), f(gyro_scale),
        f(bias_x), f(bias_y), f(bias_z), f(still_us), f(offset_us);
  }

  // The defaults for a camera model and file format: "aedat2" (jAER's raw
  // MPU-6150 axes) or any other (DV's AEDAT 4.0, camera-view axes).
  static ImuCameraConfig for_format(const std::string& format);
};

// "imu.name=value"; false if name is not an imu.* parameter; throws
// std::invalid_argument on a bad value (or an axis of 0).
bool set_imu_parameter(ImuCameraConfig& cfg, const std::string& assignment);
nlohmann::json describe(const ImuCameraConfig& cfg);

// Pinhole intrinsics in pixels.
using Intrinsics = synth::PinholeIntrinsics;
Intrinsics intrinsics(const ImuCameraConfig& cfg, int width, int height);

// The camera's angular velocity in rad/s from one sample (bias removed,
// scaled, mapped to camera axes).
std::array<double, 3> camera_rate_rad_s(const ImuCameraConfig& cfg, const std::array<double, 3>& bias_dps,
                                        const ImuSample& s);

}  // namespace edflow::metrics
