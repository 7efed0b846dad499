// The IMU stream (issue 24): jAER's DAVIS IMU words in AEDAT 2.0 (7 words a
// sample, full-scale settings), the IMUS packets of AEDAT 4.0, their counts,
// the IMU CSV, and Prophesee sensor sizes from the camera's name.
#include <gtest/gtest.h>

#include <cmath>

#include "io/imu_csv.h"
#include "io/jaer_imu.h"
#include "tests/io/io_test_util.h"

namespace edflow::io {
namespace {

std::string record(uint32_t addr, uint32_t ts) {
  uint32_t be[2] = {__builtin_bswap32(addr), __builtin_bswap32(ts)};
  return std::string(reinterpret_cast<const char*>(be), 8);
}

// One jAER IMU word: code in bits 30..28, the 16-bit value in 27..12.
uint32_t imu_word(int code, int16_t value) {
  return kJaerImuMask | (uint32_t(code) << 28) | (uint32_t(uint16_t(value)) << 12);
}

std::string imu_sample(uint32_t ts, const std::array<int16_t, 7>& raw) {
  std::string s;
  for (int c = 0; c < 7; ++c) s += record(imu_word(c, raw[size_t(c)]), ts);
  return s;
}

uint32_t davis(uint32_t rx, uint32_t ry, uint32_t pol) { return (ry << 22) | (rx << 12) | (pol << 11); }

const std::string kHeader240 = "#!AER-DAT2.0\r\n# AEChip: eu.seebetter.ini.chips.davis.DAVIS240C\r\n";

TEST(Imu, Aedat2DavisSamplesAreCountedAndDecoded) {
  test::TempDir dir;
  // accel x = 4096 (1 g at 8 g full scale), y = -8192, z = 2048; temperature
  // raw 340 (36 C); gyro 3277, -32768, 0 (100 and -1000 deg/s at 1000 deg/s).
  const std::array<int16_t, 7> raw{4096, -8192, 2048, 340, 3277, -32768, 0};
  std::string body = record(davis(1, 1, 1), 10) + imu_sample(20, raw) + record(davis(2, 1, 0), 30) +
                     imu_sample(40, raw) +
                     // a broken sample: three words, then a new one starts
                     record(imu_word(0, 1), 50) + record(imu_word(1, 1), 50) + record(imu_word(2, 1), 50) +
                     imu_sample(60, raw);
  test::write_bytes(dir.file("i.aedat"), kHeader240 + body);
  ReaderOptions o;
  o.collect_imu = true;
  auto r = open_reader(dir.file("i.aedat"), o);
  EXPECT_EQ(test::read_all(*r).size(), 2u);
  EXPECT_EQ(r->counts().imu_samples, 3u);            // was 0: every IMU word skipped, none counted
  EXPECT_EQ(r->counts().skipped_non_dvs, 7u * 3 + 3);  // every IMU word still skipped as non-DVS
  std::vector<ImuSample> s;
  EXPECT_EQ(r->take_imu(s), 3u);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].t_us, 20);
  EXPECT_EQ(s[2].t_us, 60);
  EXPECT_FLOAT_EQ(s[0].accel_g[0], 1.0f);
  EXPECT_FLOAT_EQ(s[0].accel_g[1], -2.0f);
  EXPECT_FLOAT_EQ(s[0].accel_g[2], 0.5f);
  EXPECT_FLOAT_EQ(s[0].temperature_c, 36.0f);
  EXPECT_NEAR(s[0].gyro_dps[0], 100.0, 0.02);
  EXPECT_FLOAT_EQ(s[0].gyro_dps[1], -1000.0f);
  EXPECT_FLOAT_EQ(s[0].gyro_dps[2], 0.0f);
  EXPECT_EQ(r->take_imu(s), 0u);  // handed out once
  // Another full scale (jAER's 500 deg/s, 4 g) scales the same words.
  o.imu_full_scale = {500, 4};
  auto r2 = open_reader(dir.file("i.aedat"), o);
  test::read_all(*r2);
  s.clear();
  r2->take_imu(s);
  EXPECT_FLOAT_EQ(s[0].gyro_dps[1], -500.0f);
  EXPECT_FLOAT_EQ(s[0].accel_g[0], 0.5f);
  // Without collect_imu the samples are counted only.
  auto r3 = open_reader(dir.file("i.aedat"));
  test::read_all(*r3);
  EXPECT_EQ(r3->counts().imu_samples, 3u);
  EXPECT_EQ(r3->take_imu(s), 0u);
}

// The IMUS packets of the two shared recordings: the counts of
// ../shared/data/README.md, times in order, and gravity in g (the sample
// recording; demo01's accelerometer fields are all 0 in the file).
std::vector<ImuSample> imu_of(const std::string& file, uint64_t* counted) {
  ReaderOptions o;
  o.collect_imu = true;
  auto r = open_reader(test::shared(file), o);
  std::vector<ImuSample> s;
  std::vector<Event> batch(4096);
  while (r->read(batch)) r->take_imu(s);
  r->take_imu(s);
  *counted = r->counts().imu_samples;
  return s;
}

TEST(Imu, Aedat4ImuStreamsOfTheSharedRecordings) {
  uint64_t counted = 0;
  const auto demo = imu_of("data/davis346-emlb-demo01.aedat4", &counted);
  EXPECT_EQ(counted, 510u);
  ASSERT_EQ(demo.size(), 510u);
  for (size_t i = 1; i < demo.size(); ++i) EXPECT_GE(demo[i].t_us, demo[i - 1].t_us);
  EXPECT_NEAR(demo[0].temperature_c, 29.4, 0.1);
  const auto sample = imu_of("data/davis346-sample.aedat4", &counted);
  ASSERT_EQ(sample.size(), 160u);
  double g = 0;
  for (const auto& s : sample)
    g += std::sqrt(s.accel_g[0] * s.accel_g[0] + s.accel_g[1] * s.accel_g[1] + s.accel_g[2] * s.accel_g[2]);
  EXPECT_NEAR(g / double(sample.size()), 1.0, 0.05);  // gravity: the fields and units are right
  EXPECT_NEAR(sample[0].accel_g[1], -0.995, 0.001);   // upright: -1 g on y (camera-view axes)
}

TEST(Imu, CsvRoundTripAndBadRows) {
  test::TempDir dir;
  std::vector<ImuSample> s(2);
  s[0] = {5, {0.25f, -1.0f, 0.125f}, {1.5f, -2.75f, 1e-3f}, 31.5f};
  s[1] = {9, {1.0f / 3, 0, 0}, {0, 0, 123.456f}, 30.0f};
  {
    ImuCsvWriter w(dir.file("i.csv"));
    w.write(s);
    w.close();
  }
  EXPECT_EQ(read_imu_csv(dir.file("i.csv")), s);
  test::write_bytes(dir.file("b.csv"), std::string(kImuCsvHeader) + "5,1,2,3,4,5,6,7\n3,1,2,3,4,5,x,7\n");
  try {
    read_imu_csv(dir.file("b.csv"));
    FAIL() << "no error";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
}

TEST(Imu, PropheseeSensorSizeFromThePluginName) {
  test::TempDir dir;
  test::write_bytes(dir.file("g.raw"), "% evt 3.0\n% plugin_name hal_plugin_gen41_evk3\n% end\n");
  EXPECT_EQ(open_reader(dir.file("g.raw"))->info().width, 1280);
  test::write_bytes(dir.file("v.raw"), "% evt 2.0\n% format EVT2\n% sensor_generation 3.1\n% end\n");
  auto r = open_reader(dir.file("v.raw"));
  EXPECT_EQ(r->info().width, 640);
  EXPECT_EQ(r->info().height, 480);
  // A stated geometry wins.
  test::write_bytes(dir.file("s.raw"), "% evt 3.0\n% geometry 64x32\n% plugin_name hal_plugin_gen41_evk3\n% end\n");
  EXPECT_EQ(open_reader(dir.file("s.raw"))->info().width, 64);
}

}  // namespace
}  // namespace edflow::io
