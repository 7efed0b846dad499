// HDF5: DSEC-like columns with t_offset and size attributes, float seconds
// with xs/ts names, the MVSEC N x 4 array, and files that lie or are broken.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <vector>

#include "tests/io/io_test_util.h"

namespace edflow::io {
namespace {

using test::read_all;

using test::error_of;

template <typename T>
void dataset(hid_t loc, const char* name, hid_t type, const std::vector<T>& v, int rank = 1) {
  hsize_t dims[2] = {rank == 1 ? v.size() : v.size() / 4, 4};
  hid_t space = H5Screate_simple(rank, dims, nullptr);
  hid_t d = H5Dcreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  H5Sclose(space);
}

void attribute(hid_t loc, const char* name, uint32_t v) {
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(loc, name, H5T_NATIVE_UINT32, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_UINT32, &v);
  H5Aclose(a);
  H5Sclose(space);
}

// DSEC: /events/{x,y,t,p} (u16, u16, u32 us, u8) and /t_offset.
void write_dsec(const std::string& path, size_t n, size_t t_len) {
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hid_t g = H5Gcreate2(f, "events", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<uint16_t> x(n), y(n);
  std::vector<uint32_t> t(t_len);
  std::vector<uint8_t> p(n);
  for (size_t i = 0; i < n; ++i) x[i] = uint16_t(i % 640), y[i] = uint16_t(i % 480), p[i] = uint8_t(i % 2);
  for (size_t i = 0; i < t_len; ++i) t[i] = uint32_t(i * 3);
  dataset(g, "x", H5T_NATIVE_UINT16, x);
  dataset(g, "y", H5T_NATIVE_UINT16, y);
  dataset(g, "t", H5T_NATIVE_UINT32, t);
  dataset(g, "p", H5T_NATIVE_UINT8, p);
  dataset(f, "t_offset", H5T_NATIVE_INT64, std::vector<int64_t>{1000000});
  attribute(f, "width", 640);
  attribute(f, "height", 480);
  H5Gclose(g);
  H5Fclose(f);
}

TEST(Hdf5, DsecLayoutAcrossManyChunks) {
  test::TempDir dir;
  const size_t n = 200000;  // more than one hyperslab
  write_dsec(dir.file("e.h5"), n, n);
  auto r = open_reader(dir.file("e.h5"));
  EXPECT_EQ(r->info().format, Format::Hdf5);
  EXPECT_EQ(r->info().width, 640);
  EXPECT_EQ(r->info().height, 480);
  auto ev = test::read_all(*r, 777);
  ASSERT_EQ(ev.size(), n);
  for (size_t i : {size_t{0}, size_t{65535}, size_t{65536}, n - 1})
    EXPECT_EQ(ev[i], (Event{1000000 + int64_t(i) * 3, uint16_t(i % 640), uint16_t(i % 480), uint8_t(i % 2)}))
        << i;
}

TEST(Hdf5, SecondsAsFloatAndMvsecMatrix) {
  test::TempDir dir;
  hid_t f = H5Fcreate(dir.file("s.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  dataset(f, "xs", H5T_NATIVE_INT16, std::vector<int16_t>{1, 2});
  dataset(f, "ys", H5T_NATIVE_INT16, std::vector<int16_t>{3, 4});
  dataset(f, "ts", H5T_NATIVE_DOUBLE, std::vector<double>{0.5, 0.6000004});
  dataset(f, "ps", H5T_NATIVE_INT8, std::vector<int8_t>{-1, 1});
  H5Fclose(f);
  EXPECT_EQ(read_all(dir.file("s.h5")), (std::vector<Event>{{500000, 1, 3, 0}, {600000, 2, 4, 1}}));

  f = H5Fcreate(dir.file("m.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hid_t davis = H5Gcreate2(f, "davis", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  hid_t left = H5Gcreate2(davis, "left", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  dataset(left, "events", H5T_NATIVE_DOUBLE,
          std::vector<double>{10, 20, 1504645177.1, 1, 11, 21, 1504645177.2, -1}, 2);
  H5Gclose(left);
  H5Gclose(davis);
  H5Fclose(f);
  auto ev = read_all(dir.file("m.h5"));
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].x, 10);
  EXPECT_EQ(ev[0].p, 1);
  EXPECT_NEAR(static_cast<double>(ev[1].t_us - ev[0].t_us), 100000, 1);
}

TEST(Hdf5, LyingAndBrokenFiles) {
  test::TempDir dir;
  write_dsec(dir.file("l.h5"), 100, 90);
  EXPECT_NE(error_of(dir.file("l.h5")).find("/events/t: 90 events but /events/x has 100"), std::string::npos)
      << error_of(dir.file("l.h5"));
  std::string bytes = test::read_bytes(dir.file("l.h5"));
  test::write_bytes(dir.file("cut.h5"), bytes.substr(0, 600));
  std::string err = error_of(dir.file("cut.h5"));
  EXPECT_TRUE(err.find("not a readable HDF5 file") != std::string::npos ||
              err.find("cannot") != std::string::npos)
      << err;
  hid_t f = H5Fcreate(dir.file("o.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  dataset(f, "x", H5T_NATIVE_INT32, std::vector<int32_t>{1, 700});
  dataset(f, "y", H5T_NATIVE_INT32, std::vector<int32_t>{1, 1});
  dataset(f, "t", H5T_NATIVE_INT64, std::vector<int64_t>{5, 6});
  dataset(f, "p", H5T_NATIVE_INT32, std::vector<int32_t>{1, 2});
  attribute(f, "width", 640);
  attribute(f, "height", 480);
  H5Fclose(f);
  EXPECT_NE(error_of(dir.file("o.h5")).find("event 1: polarity 2"), std::string::npos);
  hid_t g = H5Fcreate(dir.file("none.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(g);
  EXPECT_NE(error_of(dir.file("none.h5")).find("no event datasets"), std::string::npos);
}

}  // namespace
}  // namespace edflow::io
