// The IMU stream as a CSV table, one sample per line:
//   t_us,accel_x_g,accel_y_g,accel_z_g,temperature_c,gyro_x_dps,gyro_y_dps,gyro_z_dps
// (the 7 values in jAER's order; axes and signs as the file gives them).
// Written by `edflow-vp convert IN --imu-csv OUT.csv`; read back by
// `edflow-vp accuracy --imu FILE` (a gyro trace for the IMU ground truth).
#pragma once
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/imu_sample.h"

namespace edflow::io {

inline constexpr const char* kImuCsvHeader =
    "t_us,accel_x_g,accel_y_g,accel_z_g,temperature_c,gyro_x_dps,gyro_y_dps,gyro_z_dps\n";

class TextSink;

// Plain or gzip (".gz"), through the text writers' TextSink.
class ImuCsvWriter {
 public:
  explicit ImuCsvWriter(const std::string& path);
  ~ImuCsvWriter();
  void write(std::span<const ImuSample> samples);
  void close();  // flushes; errors as FormatError

 private:
  std::unique_ptr<TextSink> sink_;
};

// The whole table; throws FormatError naming the line of a bad row or a
// timestamp going backwards.
std::vector<ImuSample> read_imu_csv(const std::string& path);

}  // namespace edflow::io
