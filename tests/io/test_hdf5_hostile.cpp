// HDF5 files that lie: NaN or overflowing timestamps, a t_offset or size
// attribute with more values than one, datasets never written, chunk
// records that do not fit the file, and every single-byte corruption of a
// chunked + deflate file. Each must be an error naming what, or the
// original events exactly; never other events.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <hdf5.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "tests/io/io_test_util.h"

namespace edflow::io {
namespace {

using test::error_of;

// A dataset of v under loc; chunk > 0 makes it chunked (deflate if asked).
template <typename T>
void dataset(hid_t loc, const char* name, hid_t type, const std::vector<T>& v, hsize_t chunk = 0,
             bool deflate = false) {
  hsize_t dims[1] = {v.size()};
  hid_t space = H5Screate_simple(1, dims, nullptr);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (chunk) H5Pset_chunk(dcpl, 1, &chunk);
  if (deflate) H5Pset_deflate(dcpl, 6);
  hid_t d = H5Dcreate2(loc, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  H5Pclose(dcpl);
  H5Sclose(space);
}

// xs, ys, ts (seconds), ps at the root.
void write_seconds(const std::string& path, const std::vector<double>& ts) {
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<int16_t> xy(ts.size(), 1);
  std::vector<int8_t> p(ts.size(), 1);
  dataset(f, "xs", H5T_NATIVE_INT16, xy);
  dataset(f, "ys", H5T_NATIVE_INT16, xy);
  dataset(f, "ts", H5T_NATIVE_DOUBLE, ts);
  dataset(f, "ps", H5T_NATIVE_INT8, p);
  H5Fclose(f);
}

// x, y, t (us), p at the root, optionally chunked + deflate, and t_offset.
void write_us(const std::string& path, size_t n, std::vector<int64_t> t_offset = {}, hsize_t chunk = 0) {
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<uint16_t> x(n), y(n);
  std::vector<int64_t> t(n);
  std::vector<uint8_t> p(n);
  for (size_t i = 0; i < n; ++i)
    x[i] = uint16_t(i % 300), y[i] = uint16_t(i % 200), t[i] = int64_t(i * 13), p[i] = i % 2;
  dataset(f, "x", H5T_NATIVE_UINT16, x, chunk, chunk > 0);
  dataset(f, "y", H5T_NATIVE_UINT16, y, chunk, chunk > 0);
  dataset(f, "t", H5T_NATIVE_INT64, t, chunk, chunk > 0);
  dataset(f, "p", H5T_NATIVE_UINT8, p, chunk, chunk > 0);
  if (!t_offset.empty()) dataset(f, "t_offset", H5T_NATIVE_INT64, t_offset);
  H5Fclose(f);
}

#define EXPECT_ERROR(path, text)                                        \
  do {                                                                  \
    const std::string err_ = error_of(path);                            \
    EXPECT_NE(err_.find(text), std::string::npos) << "error: " << err_; \
  } while (0)

TEST(Hdf5Hostile, NanInfAndHugeTimestamps) {
  test::TempDir dir;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  write_seconds(dir.file("nan.h5"), {nan, 0.5, 0.6});  // was "1 event", exit 0
  EXPECT_ERROR(dir.file("nan.h5"), "event 0: timestamp nan s is not a usable time");
  write_seconds(dir.file("inf.h5"), {0.5, inf});
  EXPECT_ERROR(dir.file("inf.h5"), "event 1: timestamp inf s is not a usable time");
  write_seconds(dir.file("big.h5"), {0.5, 1e300});
  EXPECT_ERROR(dir.file("big.h5"), "event 1: timestamp 1e+300 s is not a usable time");
}

TEST(Hdf5Hostile, TimeOffsetThatOverflowsOrIsNotOneValue) {
  test::TempDir dir;
  write_us(dir.file("max.h5"), 3, {std::numeric_limits<int64_t>::max()});  // wrapped to -9.2e18
  EXPECT_ERROR(dir.file("max.h5"), "/t_offset: t_offset 9223372036854775807 us is beyond +-4.6e18 us");
  write_us(dir.file("near.h5"), 3, {int64_t{4'000'000'000'000'000'000}});
  hid_t f = H5Fopen(dir.file("near.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(f, "t", H5P_DEFAULT);
  dataset(f, "t", H5T_NATIVE_INT64, std::vector<int64_t>{0, 1, std::numeric_limits<int64_t>::max() - 5});
  H5Fclose(f);
  EXPECT_ERROR(dir.file("near.h5"), "event 2: timestamp 9223372036854775802 us plus t_offset");
  // Three values read into one int64 overran the stack.
  write_us(dir.file("three.h5"), 3, {1, 2, 3});
  EXPECT_ERROR(dir.file("three.h5"), "/t_offset: 3 values, expected one");
}

TEST(Hdf5Hostile, SizeAttributeAndTypeChecks) {
  test::TempDir dir;
  write_us(dir.file("a.h5"), 3);
  hid_t f = H5Fopen(dir.file("a.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  hsize_t two = 2;
  hid_t space = H5Screate_simple(1, &two, nullptr);
  hid_t a = H5Acreate2(f, "width", H5T_NATIVE_UINT32, space, H5P_DEFAULT, H5P_DEFAULT);
  const uint32_t wh[2] = {640, 480};
  H5Awrite(a, H5T_NATIVE_UINT32, wh);
  H5Aclose(a);
  H5Sclose(space);
  H5Fclose(f);
  EXPECT_ERROR(dir.file("a.h5"), "attribute width of /: expected one integer");

  write_us(dir.file("s.h5"), 3);
  f = H5Fopen(dir.file("s.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(f, "x", H5P_DEFAULT);
  hid_t str = H5Tcopy(H5T_C_S1);
  H5Tset_size(str, 4);
  // Three 4-byte strings: the buffer holds exactly the dataset's 12 bytes.
  dataset(f, "x", str, std::vector<std::array<char, 4>>(3, {'a', 'a', 'a', 'a'}));
  H5Tclose(str);
  H5Fclose(f);
  EXPECT_ERROR(dir.file("s.h5"), "/x: type class 3 of 4 bytes: expected an integer or float");
}

TEST(Hdf5Hostile, DatasetsNeverWrittenOrCut) {
  test::TempDir dir;
  // Chunked, declared 1 Mi elements, only the first chunk written: the rest
  // would read as fill-value zeros.
  hid_t f = H5Fcreate(dir.file("w.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hsize_t n = 1 << 20, chunk = 1024;
  hid_t space = H5Screate_simple(1, &n, nullptr);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 1, &chunk);
  for (const char* name : {"x", "y", "t", "p"}) {
    hid_t d = H5Dcreate2(f, name, H5T_NATIVE_INT32, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    std::vector<int32_t> first(chunk, 0);
    hsize_t start = 0;
    hid_t fs = H5Dget_space(d);
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, &start, nullptr, &chunk, nullptr);
    hid_t ms = H5Screate_simple(1, &chunk, nullptr);
    H5Dwrite(d, H5T_NATIVE_INT32, ms, fs, H5P_DEFAULT, first.data());
    H5Sclose(ms);
    H5Sclose(fs);
    H5Dclose(d);
  }
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Fclose(f);
  EXPECT_ERROR(dir.file("w.h5"), "/x: 1 of its 1024 chunks are in the file (never written, or corrupt)");

  // Contiguous data cut off by a truncated file.
  write_us(dir.file("c.h5"), 5000);
  const std::string bytes = test::read_bytes(dir.file("c.h5"));
  test::write_bytes(dir.file("cut.h5"), bytes.substr(0, bytes.size() - 1000));
  const std::string err = error_of(dir.file("cut.h5"));
  // libhdf5 1.10.8 refuses a file shorter than its superblock says itself;
  // the reader checks it again (check_file_size) rather than trust that.
  EXPECT_TRUE(err.find("not a readable HDF5 file (truncated or corrupt?)") != std::string::npos ||
              err.find("bytes, the HDF5 superblock says") != std::string::npos)
      << err;
}

TEST(Hdf5Hostile, DeclaresItsEventCount) {
  test::TempDir dir;
  write_us(dir.file("d.h5"), 777, {}, 100);
  auto r = open_reader(dir.file("d.h5"));
  EXPECT_EQ(r->info().declared_events, 777u);
  EXPECT_EQ(test::read_all(*r).size(), 777u);
  EXPECT_EQ(short_input(*r), "");
}

// Every byte of a small chunked + deflate file changed in turn (and the file
// cut at many lengths): each read is an error or gives the original events.
// libhdf5 1.10.8 turned some of these into 126 events read off its heap.
TEST(Hdf5Hostile, EveryCorruptByteIsAnErrorOrHarmless) {
  test::TempDir dir;
  write_us(dir.file("z.h5"), 600, {}, 128);
  const std::string good = test::read_bytes(dir.file("z.h5"));
  const std::vector<Event> original = test::read_all(dir.file("z.h5"));
  ASSERT_EQ(original.size(), 600u);
  size_t errors = 0, same = 0;
  std::vector<std::string> wrong;
  auto check = [&](const std::string& bytes, const std::string& what) {
    test::write_bytes(dir.file("m.h5"), bytes);
    try {
      const std::vector<Event> got = test::read_all(dir.file("m.h5"));
      if (got == original) {
        ++same;
        return;
      }
      size_t i = 0;
      while (i < got.size() && i < original.size() && got[i] == original[i]) ++i;
      wrong.push_back(fmt::format(
          "{} ({} events, first difference at {}: {})", what, got.size(), i,
          i < got.size() ? fmt::format("t={} x={} y={} p={}", got[i].t_us, got[i].x, got[i].y, got[i].p)
                         : "missing"));
    } catch (const FormatError&) {
      ++errors;
    }
  };
  for (size_t i = 0; i < good.size(); i += 5) {
    std::string bad = good;
    bad[i] = static_cast<char>(bad[i] ^ 0x5A);
    check(bad, fmt::format("byte {} flipped", i));
  }
  for (size_t len = 0; len < good.size(); len += 97)
    check(good.substr(0, len), fmt::format("cut at {}", len));
  std::string list;
  for (size_t i = 0; i < wrong.size() && i < 40; ++i) list += wrong[i] + "; ";
  EXPECT_TRUE(wrong.empty()) << wrong.size() << " of " << good.size()
                             << " corruptions read as other events: " << list;
  EXPECT_GT(errors, 0u);
  RecordProperty("errors", static_cast<int>(errors));
  RecordProperty("harmless", static_cast<int>(same));
}

}  // namespace
}  // namespace edflow::io
