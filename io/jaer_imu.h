// jAER's DAVIS IMU words in AEDAT 2.0 (jAER DavisChip / IMUSample): an
// address with bits 31, 11 and 10 set (0x80000C00) is an IMU word; bits
// 30..28 say which of the 7 values of a sample it carries (0..2 accel x,
// y, z; 3 temperature; 4..6 gyro x, y, z) and bits 27..12 the value as a
// signed 16-bit reading of the MPU-6150. A sample is 7 consecutive words,
// codes 0 to 6, with the sample's timestamp on each.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/imu_sample.h"

namespace edflow::io {

inline constexpr uint32_t kJaerImuMask = 0x80000C00u;
inline bool is_jaer_imu_word(uint32_t addr) { return (addr & kJaerImuMask) == kJaerImuMask; }

// The 7 raw readings in physical units: accel LSB = accel full scale /
// 32768 g, gyro LSB = gyro full scale / 32768 deg/s, temperature
// raw / 340 + 35 degrees C (MPU-6150 data sheet; jAER IMUSample). The axes
// and signs stay the chip's: jAER's own getters flip x and z of the gyro
// and x of the accelerometer into its camera view (metrics/imu_camera.h).
ImuSample jaer_imu_sample(int64_t t_us, const std::array<int16_t, 7>& raw, const ImuFullScale& fs);

// Puts the words of a stream back into samples. A word out of sequence
// (a code other than the next expected) ends the partial sample; code 0
// always starts a new one. Such broken samples are counted, not handed out.
class JaerImuAssembler {
 public:
  explicit JaerImuAssembler(ImuFullScale fs) : fs_(fs) {}
  // One IMU word; returns the sample it completes.
  std::optional<ImuSample> feed(uint32_t addr, int64_t t_us);
  uint64_t broken() const { return broken_; }

 private:
  ImuFullScale fs_;
  std::array<int16_t, 7> raw_{};
  int next_ = 0;  // the code expected next; 0 when no sample is open
  int64_t t_us_ = 0;
  uint64_t broken_ = 0;
};

}  // namespace edflow::io
