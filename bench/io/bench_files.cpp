#include "bench/io/bench_files.h"

#include <hdf5.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace edflow::io::bench {

uint32_t SyntheticStream::next() {
  state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;  // Knuth's MMIX LCG
  return static_cast<uint32_t>(state_ >> 33);
}

void SyntheticStream::fill(std::vector<Event>& out) {
  size_t i = 0;
  while (i < out.size()) {
    const uint32_t r = next();
    const uint32_t k = 1 + (r & 7), y = (r >> 3) % 260, x0 = (r >> 12) % (346 - 8);
    const auto p = static_cast<uint8_t>((r >> 30) & 1);
    ++t_;
    for (uint32_t j = 0; j < k && i < out.size(); ++j) out[i++] = {t_, uint16_t(x0 + j), uint16_t(y), p};
  }
}

namespace {

StreamInfo davis346() {
  StreamInfo info;
  info.width = 346;
  info.height = 260;
  info.chip = "DAVIS346";
  return info;
}

// libcaer AEDAT 3.1 packets of 4096 polarity events (the library has no writer).
void write_aedat31(const std::string& path, uint64_t events) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot create " + path);
  const char head[] = "#!AER-DAT3.1\r\n#Format: RAW\r\n#Source 1: DAVIS346B\r\n#!END-HEADER\r\n";
  std::fwrite(head, 1, sizeof head - 1, f);
  SyntheticStream s;
  std::vector<Event> ev(4096);
  std::vector<uint32_t> words;
  for (uint64_t done = 0; done < events; done += ev.size()) {
    ev.resize(std::min<uint64_t>(4096, events - done));
    s.fill(ev);
    const auto n = static_cast<int32_t>(ev.size());
    int32_t h[7] = {
        1 | (1 << 16), 8, 4, 0, n, n, n};  // type 1, source 1; size; offset; overflow; cap; num; valid
    std::fwrite(h, 4, 7, f);
    words.clear();
    for (const Event& e : ev) {
      words.push_back((uint32_t{e.x} << 17) | (uint32_t{e.y} << 2) | (uint32_t{e.p} << 1) | 1u);
      words.push_back(static_cast<uint32_t>(e.t_us & 0x7FFFFFFF));
    }
    std::fwrite(words.data(), 4, words.size(), f);
  }
  std::fclose(f);
}

// DSEC layout, written in chunks through an extensible dataset per column.
void write_hdf5(const std::string& path, uint64_t events) {
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hid_t g = H5Gcreate2(f, "events", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const char* names[4] = {"x", "y", "t", "p"};
  hid_t types[4] = {H5T_NATIVE_UINT16, H5T_NATIVE_UINT16, H5T_NATIVE_INT64, H5T_NATIVE_UINT8};
  hsize_t dims = events;
  hid_t space = H5Screate_simple(1, &dims, nullptr);
  hid_t d[4];
  for (int i = 0; i < 4; ++i)
    d[i] = H5Dcreate2(g, names[i], types[i], space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  SyntheticStream s;
  std::vector<Event> ev(1 << 16);
  std::vector<uint16_t> x, y;
  std::vector<int64_t> t;
  std::vector<uint8_t> p;
  for (hsize_t done = 0; done < events; done += ev.size()) {
    ev.resize(std::min<hsize_t>(1 << 16, events - done));
    s.fill(ev);
    x.clear(), y.clear(), t.clear(), p.clear();
    for (const Event& e : ev) x.push_back(e.x), y.push_back(e.y), t.push_back(e.t_us), p.push_back(e.p);
    hsize_t count = ev.size();
    hid_t mem = H5Screate_simple(1, &count, nullptr);
    const void* bufs[4] = {x.data(), y.data(), t.data(), p.data()};
    for (int i = 0; i < 4; ++i) {
      hid_t fs = H5Dget_space(d[i]);
      H5Sselect_hyperslab(fs, H5S_SELECT_SET, &done, nullptr, &count, nullptr);
      H5Dwrite(d[i], types[i], mem, fs, H5P_DEFAULT, bufs[i]);
      H5Sclose(fs);
    }
    H5Sclose(mem);
  }
  for (hid_t di : d) H5Dclose(di);
  H5Sclose(space);
  H5Gclose(g);
  H5Fclose(f);
}

}  // namespace

void write_file(Format f, const std::string& path, uint64_t events) {
  if (f == Format::Aedat31) return write_aedat31(path, events);
  if (f == Format::Hdf5) return write_hdf5(path, events);
  auto w = open_writer(path, davis346(), f);
  SyntheticStream s;
  std::vector<Event> ev(1 << 16);
  for (uint64_t done = 0; done < events; done += ev.size()) {
    ev.resize(std::min<uint64_t>(ev.size(), events - done));
    s.fill(ev);
    w->write(ev);
  }
  w->close();
}

}  // namespace edflow::io::bench
