// An HDF5 file that declares huge datasets but stores nothing of them (a
// few KB declaring 2^36 events in chunks never written) fails at once with
// a clear error, before any read: the chunks would read back as fill
// values, and reading 2^36 of them took 20+ minutes (issue 18). The real
// layouts (every chunk written) still read.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <hdf5.h>

#include "io/event_stream.h"
#include "tests/support/spawn_tool.h"

namespace fs = std::filesystem;

namespace {

struct Dir {
  fs::path path = fs::temp_directory_path() / ("edflow_h5_" + std::to_string(::getpid()));
  Dir() { fs::create_directories(path); }
  ~Dir() { fs::remove_all(path); }
};

// /events/{x,y,t,p} of `n` elements; the first `written` are written.
void write_columns(const std::string& path, hsize_t n, hsize_t written, bool chunked) {
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hid_t g = H5Gcreate2(f, "events", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  for (const char* name : {"x", "y", "t", "p"}) {
    hid_t space = H5Screate_simple(1, &n, nullptr);
    hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
    const hsize_t chunk = 4096;
    if (chunked) H5Pset_chunk(plist, 1, &chunk);
    hid_t d = H5Dcreate2(g, name, H5T_NATIVE_INT64, space, H5P_DEFAULT, plist, H5P_DEFAULT);
    if (written) {
      std::vector<int64_t> v(written);
      for (hsize_t i = 0; i < written; ++i) v[i] = name[0] == 't' ? int64_t(i) : int64_t(i % 2);
      hid_t file_space = H5Dget_space(d);
      const hsize_t start = 0;
      H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &start, nullptr, &written, nullptr);
      hid_t mem = H5Screate_simple(1, &written, nullptr);
      H5Dwrite(d, H5T_NATIVE_INT64, mem, file_space, H5P_DEFAULT, v.data());
      H5Sclose(mem);
      H5Sclose(file_space);
    }
    H5Dclose(d);
    H5Pclose(plist);
    H5Sclose(space);
  }
  H5Gclose(g);
  H5Fclose(f);
}

std::string error_of(const std::string& path) {
  try {
    auto r = edflow::io::open_reader(path);
    std::vector<edflow::Event> buf(1 << 16);
    while (r->read(buf) > 0) {
    }
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Hdf5Unwritten, HugeChunkedDatasetsNeverWrittenFailFast) {
  Dir dir;
  const std::string path = (dir.path / "huge.h5").string();
  write_columns(path, hsize_t{1} << 36, 0, true);
  EXPECT_LT(fs::file_size(path), 1u << 20);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = error_of(path);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_NE(e.find("/events/x"), std::string::npos) << e;
  EXPECT_NE(e.find("never written"), std::string::npos) << e;
}

TEST(Hdf5Unwritten, PartlyWrittenChunksAndUnwrittenContiguousFail) {
  Dir dir;
  const std::string part = (dir.path / "part.h5").string(), flat = (dir.path / "flat.h5").string();
  write_columns(part, 100000, 5000, true);
  EXPECT_NE(error_of(part).find("never written"), std::string::npos) << error_of(part);
  write_columns(flat, hsize_t{1} << 30, 0, false);
  EXPECT_NE(error_of(flat).find("never written"), std::string::npos) << error_of(flat);
}

TEST(Hdf5Unwritten, FullyWrittenFilesStillRead) {
  Dir dir;
  for (bool chunked : {true, false}) {
    const std::string path = (dir.path / "ok.h5").string();
    write_columns(path, 10000, 10000, chunked);
    EXPECT_EQ(error_of(path), "") << (chunked ? "chunked" : "contiguous");
  }
}

TEST(Hdf5Unwritten, TheRunEndsAtOnceWithTheError) {
  Dir dir;
  const std::string path = (dir.path / "huge.h5").string();
  write_columns(path, hsize_t{1} << 36, 0, true);
  const auto r = edflow::test::spawn_edflow({"run", "--quiet", "--input", path}, {.limit_s = 30});
  EXPECT_FALSE(r.timed_out);
  EXPECT_TRUE(r.exited && r.exit_code != 0);
  EXPECT_LT(r.wall_s, 10.0);
}

}  // namespace
