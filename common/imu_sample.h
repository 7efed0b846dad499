// One sample of the camera's inertial measurement unit (the DAVIS's
// InvenSense MPU-6150 / MPU-6500: accelerometer, gyroscope, temperature),
// in physical units and on the axes the file gives them: which IMU axis
// is which camera axis, and its sign, is the business of whoever uses the
// sample (metrics/imu_camera.h maps them per camera model).
#pragma once
#include <array>
#include <cstdint>

namespace edflow {

struct ImuSample {
  int64_t t_us = 0;                     // on the events' time base
  std::array<float, 3> accel_g{};       // x, y, z in g (9.81 m/s^2)
  std::array<float, 3> gyro_dps{};      // x, y, z in degrees per second
  float temperature_c = 0;              // degrees Celsius

  friend bool operator==(const ImuSample&, const ImuSample&) = default;
};

// The full-scale ranges an MPU-6150 was set to, which the raw 16-bit words
// of an AEDAT 2.0 file do not record: LSB = full scale / 32768 (MPU-6150
// data sheet, FS_SEL 250/500/1000/2000 deg/s, AFS_SEL 2/4/8/16 g). The
// defaults are jAER's own (ImuControl: GyroFullScaleDegPerSec1000,
// ImuAccelScaleG8), so a jAER recording made without changing them reads
// right. AEDAT 4.0 stores physical units and needs neither.
struct ImuFullScale {
  double gyro_dps = 1000;
  double accel_g = 8;
};

}  // namespace edflow
