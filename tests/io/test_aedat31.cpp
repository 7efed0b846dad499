// AEDAT 3.1: crafted libcaer packets (polarity with tsOverflow, other packet
// types skipped and counted, invalid events), and bad headers.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstring>

#include "tests/io/io_test_util.h"

namespace edflow::io {
namespace {

using test::read_all;

using test::error_of;

template <typename T>
void put(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}

std::string packet(int16_t type, int32_t size, int32_t overflow, int32_t capacity, int32_t number,
                   const std::string& events) {
  std::string p;
  put<int16_t>(p, type);
  put<int16_t>(p, 1);  // source
  put<int32_t>(p, size);
  put<int32_t>(p, 4);  // TS offset
  put<int32_t>(p, overflow);
  put<int32_t>(p, capacity);
  put<int32_t>(p, number);
  put<int32_t>(p, number);  // valid
  return p + events;
}

std::string polarity(uint32_t x, uint32_t y, uint32_t p, int32_t t, bool valid = true) {
  std::string s;
  put<uint32_t>(s, (x << 17) | (y << 2) | (p << 1) | (valid ? 1u : 0u));
  put<int32_t>(s, t);
  return s;
}

const std::string kHeader = "#!AER-DAT3.1\r\n#Format: RAW\r\n#Source 1: DAVIS346B\r\n#!END-HEADER\r\n";

TEST(Aedat31, PolarityPacketsAndSkippedOnes) {
  test::TempDir dir;
  std::string f = kHeader;
  f += packet(1, 8, 0, 3, 3,
              polarity(1, 2, 1, 100) + polarity(3, 4, 0, 110, false) + polarity(345, 259, 0, 120));
  f += packet(3, 36, 0, 2, 2, std::string(72, '\0'));                         // 2 IMU6 samples
  f += packet(2, 100, 0, 1, 1, std::string(100, '\0'));                       // 1 frame
  f += packet(0, 8, 0, 1, 1, std::string(8, '\0'));                           // 1 special event
  f += packet(1, 8, 1, 2, 1, polarity(7, 8, 1, 5) + std::string(8, '\x55'));  // overflow 1, spare capacity
  test::write_bytes(dir.file("a.aedat"), f);
  auto r = open_reader(dir.file("a.aedat"));
  EXPECT_EQ(r->info().format, Format::Aedat31);
  EXPECT_EQ(r->info().chip, "DAVIS346");
  EXPECT_EQ(r->info().width, 346);
  auto ev = test::read_all(*r, 1);
  std::vector<Event> expect{{100, 1, 2, 1}, {120, 345, 259, 0}, {(int64_t{1} << 31) + 5, 7, 8, 1}};
  EXPECT_EQ(ev, expect);
  EXPECT_EQ(r->counts().skipped_invalid, 1u);
  EXPECT_EQ(r->counts().imu_samples, 2u);
  EXPECT_EQ(r->counts().frames, 1u);
  EXPECT_EQ(r->counts().skipped_non_dvs, 4u);
}

TEST(Aedat31, BadInput) {
  test::TempDir dir;
  const size_t h = kHeader.size();
  test::write_bytes(dir.file("m.aedat"), "#!AER-DAT2.0\r\n");
  ReaderOptions a3;
  a3.format = Format::Aedat31;
  EXPECT_NE(error_of(dir.file("m.aedat"), a3).find("offset 0: wrong magic"), std::string::npos);
  test::write_bytes(dir.file("e.aedat"), "#!AER-DAT3.1\r\n#Format: RAW\r\n");
  EXPECT_NE(error_of(dir.file("e.aedat")).find("no #!END-HEADER"), std::string::npos);
  test::write_bytes(dir.file("l.aedat"), kHeader + packet(1, 8, 0, 1000, 1000, polarity(1, 1, 1, 1)));
  EXPECT_NE(error_of(dir.file("l.aedat"))
                .find(fmt::format("offset {}: packet header says 8000 bytes of events but only 8 remain", h)),
            std::string::npos);
  test::write_bytes(dir.file("n.aedat"), kHeader + packet(1, 8, 0, 1, 2, polarity(1, 1, 1, 1)));
  EXPECT_NE(error_of(dir.file("n.aedat")).find("capacity 1, number 2"), std::string::npos);
  test::write_bytes(dir.file("t.aedat"), kHeader + packet(1, 8, 0, 1, 1, polarity(1, 1, 1, 1)) + "abc");
  EXPECT_NE(error_of(dir.file("t.aedat")).find(fmt::format("offset {}: truncated: 3 bytes left", h + 36)),
            std::string::npos);
  test::write_bytes(dir.file("x.aedat"), kHeader + packet(1, 8, 0, 1, 1, polarity(400, 1, 1, 1)));
  EXPECT_NE(
      error_of(dir.file("x.aedat")).find(fmt::format("offset {}: event at x=400 y=1 is outside", h + 28)),
      std::string::npos);
}

}  // namespace
}  // namespace edflow::io
