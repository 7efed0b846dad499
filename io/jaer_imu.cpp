#include "io/jaer_imu.h"

namespace edflow::io {

ImuSample jaer_imu_sample(int64_t t_us, const std::array<int16_t, 7>& raw, const ImuFullScale& fs) {
  const double accel_lsb = fs.accel_g / 32768.0, gyro_lsb = fs.gyro_dps / 32768.0;
  ImuSample s;
  s.t_us = t_us;
  for (int i = 0; i < 3; ++i) {
    s.accel_g[i] = static_cast<float>(raw[i] * accel_lsb);
    s.gyro_dps[i] = static_cast<float>(raw[4 + i] * gyro_lsb);
  }
  s.temperature_c = static_cast<float>(raw[3] / 340.0 + 35.0);
  return s;
}

std::optional<ImuSample> JaerImuAssembler::feed(uint32_t addr, int64_t t_us) {
  const int code = static_cast<int>((addr >> 28) & 0x7u);
  const auto value = static_cast<int16_t>(static_cast<uint16_t>((addr >> 12) & 0xFFFFu));
  if (code == 0) {
    if (next_ != 0) ++broken_;
    next_ = 0;
    t_us_ = t_us;
  } else if (code != next_) {
    if (next_ != 0) ++broken_;  // a word lost or out of order: the sample is not whole
    next_ = 0;
    return std::nullopt;
  }
  raw_[static_cast<size_t>(code)] = value;
  next_ = code + 1;
  if (next_ < 7) return std::nullopt;
  next_ = 0;
  return jaer_imu_sample(t_us_, raw_, fs_);
}

}  // namespace edflow::io
