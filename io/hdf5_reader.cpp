// HDF5 event files through Debian's HDF5 C library, in the layouts people
// publish: DSEC (`/events/{x,y,t,p}`, t in us, plus `/t_offset`), the same
// names at the root or under `/CD/events`, the `xs, ys, ts, ps` naming
// (ts in seconds when floating point), and MVSEC (`/davis/left/events`, an
// N x 4 float array of x, y, t in seconds, p in -1/1). Read in hyperslabs of
// a fixed size: constant memory for any file.
//
// A file is checked against itself before a value is read (every dataset's
// type, shape, extent, layout and chunks against the file's size), and what
// the library returns is checked again (finite, in range, no overflow), so a
// corrupt or hostile file is an error, never made-up events.
//
// The library is opened on first use (dlopen), not linked: Debian's libhdf5
// needs ~35 more shared libraries (curl, GnuTLS, Kerberos, LDAP, ...) whose
// loading and constructors cost every start of edflow-vp several ms, and few
// runs read HDF5. Only hdf5.h's types and constants are used at compile time.
#include <dlfcn.h>
#include <fmt/format.h>
#include <hdf5.h>
// hdf5.h's flag macros (H5F_ACC_RDONLY) call H5check() and H5open(), which
// are linked symbols; load_hdf5 makes both calls once instead.
#undef H5CHECK
#define H5CHECK
#undef H5OPEN
#define H5OPEN

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <optional>
#include <vector>

#include "io/formats.h"
#include "io/reader_base.h"

namespace edflow::io {

namespace {

constexpr hsize_t kChunk = 1 << 16;
// A chunk this large (uncompressed) is no event file's: DSEC and MVSEC use
// well under 1 MiB. Bounds what one H5Dread of a lying file can allocate.
constexpr uint64_t kMaxChunkBytes = uint64_t{64} << 20;
// deflate, the only compression Debian's libhdf5 reads without plugins,
// cannot shrink data by more than ~1032:1.
constexpr uint64_t kMaxDeflateRatio = 1100;
// Timestamps beyond +-2^62 us (146,000 years) are corrupt, and leave room
// for t_offset without overflow checks downstream.
constexpr double kMaxAbsUs = 4.6e18;

// The HDF5 functions the reader calls, looked up by name in the library.
#define EDFLOW_HDF5_FUNCTIONS(X)                                                                   \
  X(H5check_version) X(H5open) X(H5Eset_auto2) X(H5Fopen) X(H5Fclose) X(H5Lexists) X(H5Oexists_by_name) \
  X(H5Dopen2) X(H5Dclose) X(H5Dget_space) X(H5Dget_type) X(H5Dread) X(H5Sclose) X(H5Screate_simple)     \
  X(H5Sget_simple_extent_ndims) X(H5Sget_simple_extent_dims) X(H5Sselect_hyperslab) X(H5Tclose)        \
  X(H5Tget_class) X(H5Aexists_by_name) X(H5Aopen_by_name) X(H5Aread) X(H5Aclose)                      \
  EDFLOW_HDF5_CHECK_FUNCTIONS(X)
// Those the checks of a file against itself call (check_dataset and after).
#define EDFLOW_HDF5_CHECK_FUNCTIONS(X)                                                                  \
  X(H5Fget_filesize) X(H5Dget_create_plist) X(H5Pclose) X(H5Pget_layout) X(H5Pget_chunk)               \
  X(H5Pget_nfilters) X(H5Dget_storage_size) X(H5Dget_offset) X(H5Dget_num_chunks)                      \
  X(H5Dget_chunk_storage_size) X(H5Tget_size) X(H5Sget_simple_extent_npoints) X(H5Aget_space)         \
  X(H5Aget_type) X(H5Tget_precision) X(H5Tget_offset) X(H5Iget_name)

struct Hdf5Api {
#define EDFLOW_HDF5_MEMBER(f) decltype(&::f) f = nullptr;
  EDFLOW_HDF5_FUNCTIONS(EDFLOW_HDF5_MEMBER)
#undef EDFLOW_HDF5_MEMBER
  // What H5T_NATIVE_DOUBLE etc. expand to: H5open(), then these globals.
  hid_t native_double = H5I_INVALID_HID, native_int64 = H5I_INVALID_HID, native_uint32 = H5I_INVALID_HID;
};

// Opens the library the build was configured with (EDFLOW_HDF5_SONAME, from
// CMake); nullptr and the reason if it or one of its symbols is missing.
const Hdf5Api* load_hdf5(std::string& error) {
  // Global, and symbols looked up as the linker would: in a process that also
  // links HDF5 (the HDF5 tests), the live H5T_NATIVE_*_g are the
  // executable's copies (copy relocations), not the library's own.
  if (!dlopen(EDFLOW_HDF5_SONAME, RTLD_NOW | RTLD_GLOBAL)) {
    error = dlerror();
    return nullptr;
  }
  static Hdf5Api api;
  auto find = [&](const char* name) {
    void* sym = dlsym(RTLD_DEFAULT, name);
    if (!sym) error = fmt::format("{} has no symbol {}", EDFLOW_HDF5_SONAME, name);
    return sym;
  };
#define EDFLOW_HDF5_LOOKUP(f) api.f = reinterpret_cast<decltype(api.f)>(find(#f));
  EDFLOW_HDF5_FUNCTIONS(EDFLOW_HDF5_LOOKUP)
#undef EDFLOW_HDF5_LOOKUP
  const auto* native_double = static_cast<const hid_t*>(find("H5T_NATIVE_DOUBLE_g"));
  const auto* native_int64 = static_cast<const hid_t*>(find("H5T_NATIVE_INT64_g"));
  const auto* native_uint32 = static_cast<const hid_t*>(find("H5T_NATIVE_UINT32_g"));
  if (!error.empty()) return nullptr;
  // The header/library version check H5check() makes (aborts on a mismatch).
  if (api.H5check_version(H5_VERS_MAJOR, H5_VERS_MINOR, H5_VERS_RELEASE) < 0 || api.H5open() < 0) {
    error = "H5check_version or H5open failed";
    return nullptr;
  }
  api.native_double = *native_double;
  api.native_int64 = *native_int64;
  api.native_uint32 = *native_uint32;
  return &api;
}

// The library, loaded on the first call in the process.
const Hdf5Api& hdf5(const std::string& path) {
  static std::string error;
  static const Hdf5Api* api = load_hdf5(error);
  if (!api)
    throw FormatError(path, "",
                      fmt::format("reading HDF5 needs the HDF5 C library (Debian: libhdf5-dev, installed by "
                                  "setup.sh): {}",
                                  error));
  return *api;
}

// Owns an HDF5 identifier.
struct Id {
  hid_t id = H5I_INVALID_HID;
  herr_t (*close)(hid_t) = nullptr;
  Id() = default;
  Id(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Id(Id&& o) noexcept : id(o.id), close(o.close) { o.id = H5I_INVALID_HID; }
  Id& operator=(Id&& o) noexcept {
    std::swap(id, o.id);
    std::swap(close, o.close);
    return *this;
  }
  ~Id() {
    if (id >= 0 && close) close(id);
  }
  bool ok() const { return id >= 0; }
};

class Hdf5Reader final : public ReaderBase {
 public:
  Hdf5Reader(const std::string& path, const ReaderOptions& opts)
      : ReaderBase(Format::Hdf5, path, opts), h5_(hdf5(path)) {
    h5_.H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become FormatError, not stderr dumps
    file_ = Id(h5_.H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), h5_.H5Fclose);
    if (!file_.ok()) throw FormatError(path, "offset 0", "not a readable HDF5 file (truncated or corrupt?)");
    check_file_size(path);
    if (!open_columns() && !open_matrix())
      throw FormatError(path, "",
                        "no event datasets: expected x, y, t, p (or xs, ys, ts, ps) under /events, /, "
                        "/CD/events, or an N x 4 /davis/left/events");
    for (const Id* d : {&cols_[0], &cols_[1], &cols_[2], &cols_[3], &matrix_})
      if (d->ok()) check_stored(*d);
    read_size_attributes();
    info_.declared_events = total_;
  }

  void fill(std::span<Event> out, size_t& n) override {
    while (n < out.size() && (buf_next_ < buf_len_ || next_ < total_)) {
      if (buf_next_ == buf_len_) load();
      for (; buf_next_ < buf_len_ && n < out.size(); ++buf_next_) {
        const uint64_t index = next_ - (buf_len_ - buf_next_);
        const double xv = x_[buf_next_], yv = y_[buf_next_], pv = p_[buf_next_];
        const Where w{Where::Index, index};
        const int64_t t = timestamp(buf_next_, w);
        if (pv != -1 && pv != 0 && pv != 1) fail(w, fmt::format("polarity {} (expected -1, 0 or 1)", pv));
        if (std::isnan(xv) || std::isnan(yv))
          fail(w, fmt::format("coordinate x={} y={} is not a number", xv, yv));
        if (!(xv >= 0 && yv >= 0 && xv <= 65535 && yv <= 65535) || xv != std::floor(xv) ||
            yv != std::floor(yv)) {
          // Clamped: a double beyond int64 has no defined conversion.
          reject_coordinates(static_cast<int64_t>(std::clamp(xv, -1e9, 1e9)),
                             static_cast<int64_t>(std::clamp(yv, -1e9, 1e9)), t, w);
          continue;
        }
        const Event e{t, static_cast<uint16_t>(xv), static_cast<uint16_t>(yv), static_cast<uint8_t>(pv > 0)};
        if (accept(e, w)) out[n++] = e;
      }
    }
  }

 private:
  // The library checks every address against the end the superblock gives;
  // a file shorter than that (cut) would read zeros past its real end.
  void check_file_size(const std::string& path) {
    std::error_code ec;
    file_bytes_ = std::filesystem::file_size(path, ec);
    hsize_t declared = 0;
    if (ec || h5_.H5Fget_filesize(file_.id, &declared) < 0 || declared > file_bytes_)
      throw FormatError(
          path, "", fmt::format("truncated: {} bytes, the HDF5 superblock says {}", file_bytes_, declared));
  }

  // Event i's time in us, t_offset added. NaN, infinite, huge or
  // overflowing values are errors: their conversion is undefined, and a
  // wrapped sum would put the event 292,000 years away.
  int64_t timestamp(size_t i, Where w) const {
    int64_t t = 0;
    if (seconds_) {
      const double us = tf_[i] * 1e6;
      if (!(std::fabs(us) <= kMaxAbsUs))
        fail(w,
             fmt::format("timestamp {} s is not a usable time (NaN, infinite or beyond 4.6e12 s)", tf_[i]));
      t = std::llround(us);
    } else {
      t = ti_[i];
    }
    int64_t sum = 0;
    if (__builtin_add_overflow(t, t_offset_, &sum) || std::fabs(static_cast<double>(sum)) > kMaxAbsUs)
      fail(w, fmt::format("timestamp {} us plus t_offset {} us is beyond +-4.6e18 us (corrupt file?)", t,
                          t_offset_));
    return sum;
  }

  bool exists(hid_t file, const std::string& path) const {
    // Check each level: H5Lexists fails on a path whose parent is missing.
    size_t at = 0;
    while ((at = path.find('/', at + 1)) != std::string::npos)
      if (h5_.H5Lexists(file, path.substr(0, at).c_str(), H5P_DEFAULT) <= 0) return false;
    return h5_.H5Lexists(file, path.c_str(), H5P_DEFAULT) > 0;
  }

  bool open_columns() {
    for (const char* group : {"/events", "", "/CD/events"}) {
      for (const auto& names : {std::array<const char*, 4>{"x", "y", "t", "p"}, {"xs", "ys", "ts", "ps"}}) {
        std::array<std::string, 4> paths;
        bool all = true;
        for (int i = 0; i < 4; ++i)
          all = all && exists(file_.id, paths[i] = fmt::format("{}/{}", group, names[i]));
        if (!all) continue;
        for (int i = 0; i < 4; ++i) {
          cols_[i] = open_1d(paths[i]);
          check_dataset(cols_[i], paths[i]);
        }
        total_ = length_of(cols_[0], paths[0]);
        for (int i = 1; i < 4; ++i)
          if (hsize_t len = length_of(cols_[i], paths[i]); len != total_)
            throw FormatError(
                info_.source, paths[i],
                fmt::format("{} events but {} has {} (the datasets disagree)", len, paths[0], total_));
        seconds_ = is_float(cols_[2]);
        if (exists(file_.id, "/t_offset")) t_offset_ = read_t_offset();
        group_ = group;
        return true;
      }
    }
    return false;
  }

  bool open_matrix() {
    for (const char* path : {"/davis/left/events", "/davis/right/events", "/events"}) {
      if (!exists(file_.id, path) || h5_.H5Oexists_by_name(file_.id, path, H5P_DEFAULT) <= 0) continue;
      Id d(h5_.H5Dopen2(file_.id, path, H5P_DEFAULT), h5_.H5Dclose);
      if (!d.ok()) continue;
      Id space(h5_.H5Dget_space(d.id), h5_.H5Sclose);
      hsize_t dims[2] = {0, 0};
      if (h5_.H5Sget_simple_extent_ndims(space.id) != 2) continue;
      h5_.H5Sget_simple_extent_dims(space.id, dims, nullptr);
      if (dims[1] != 4)
        throw FormatError(info_.source, path, fmt::format("{} columns, expected 4 (x, y, t, p)", dims[1]));
      check_dataset(d, path);
      total_ = dims[0];
      seconds_ = is_float(d);
      matrix_ = std::move(d);
      group_ = path;
      return true;
    }
    return false;
  }

  // A dataset's declared extent must be stored in the file: chunks never
  // written read back as fill values, and a 2^36-element extent of them
  // took 20 minutes to read as "events". Checked before the first read.
  void check_stored(const Id& d) {
    Id space(h5_.H5Dget_space(d.id), h5_.H5Sclose), type(h5_.H5Dget_type(d.id), h5_.H5Tclose);
    Id plist(h5_.H5Dget_create_plist(d.id), h5_.H5Pclose);
    hsize_t dims[2] = {0, 0}, chunk[2] = {0, 0};
    const int rank = h5_.H5Sget_simple_extent_ndims(space.id);
    if (rank < 1 || rank > 2 || h5_.H5Sget_simple_extent_dims(space.id, dims, nullptr) < 0) return;  // open_* says
    char name[256] = "";
    h5_.H5Iget_name(d.id, name, sizeof name);
    const std::string what = name;
    const auto fail_stored = [&](const std::string& why) {
      throw FormatError(info_.source, what, fmt::format("a dataset of {} elements: {}", dims[0], why));
    };
    hsize_t file_bytes = 0;
    h5_.H5Fget_filesize(file_.id, &file_bytes);
    const hsize_t stored = h5_.H5Dget_storage_size(d.id);
    if (stored > file_bytes) fail_stored(fmt::format("{} bytes stored in a file of {}", stored, file_bytes));
    if (h5_.H5Pget_layout(plist.id) == H5D_CHUNKED) {
      if (h5_.H5Pget_chunk(plist.id, rank, chunk) != rank || chunk[0] == 0 || (rank == 2 && chunk[1] == 0))
        fail_stored("unreadable chunk sizes");
      hsize_t needed = 1, written = 0;
      for (int i = 0; i < rank; ++i) needed *= dims[i] / chunk[i] + (dims[i] % chunk[i] != 0);
      if (h5_.H5Dget_num_chunks(d.id, space.id, &written) < 0) fail_stored("cannot count its chunks");
      if (written < needed)
        fail_stored(fmt::format("{} of its {} chunks were never written (they would read as fill "
                                "values, not events)", needed - written, needed));
    } else if (const long double declared = static_cast<long double>(dims[0]) * (rank == 2 ? dims[1] : 1) *
                                              static_cast<long double>(h5_.H5Tget_size(type.id));
               declared > static_cast<long double>(stored)) {
      fail_stored(fmt::format("{} bytes declared but {} stored (never written?)", declared, stored));
    }
  }

  Id open_1d(const std::string& path) {
    Id d(h5_.H5Dopen2(file_.id, path.c_str(), H5P_DEFAULT), h5_.H5Dclose);
    if (!d.ok()) throw FormatError(info_.source, path, "cannot open the dataset");
    return d;
  }

  hsize_t length_of(const Id& d, const std::string& path) {
    Id space(h5_.H5Dget_space(d.id), h5_.H5Sclose);
    if (h5_.H5Sget_simple_extent_ndims(space.id) != 1)
      throw FormatError(info_.source, path, "expected a 1-D dataset");
    hsize_t len = 0;
    h5_.H5Sget_simple_extent_dims(space.id, &len, nullptr);
    return len;
  }

  bool is_float(const Id& d) const {
    Id type(h5_.H5Dget_type(d.id), h5_.H5Tclose);
    return h5_.H5Tget_class(type.id) == H5T_FLOAT;
  }

  // Checks a dataset against the file before a value is read: a number type,
  // and storage that was written and lies inside the file.
  void check_dataset(const Id& d, const std::string& path) {
    Id type(h5_.H5Dget_type(d.id), h5_.H5Tclose);
    const H5T_class_t cls = h5_.H5Tget_class(type.id);
    const size_t size = h5_.H5Tget_size(type.id);
    if ((cls != H5T_INTEGER && cls != H5T_FLOAT) || size == 0 || size > 8)
      throw FormatError(
          info_.source, path,
          fmt::format("type class {} of {} bytes: expected an integer or float of at most 8 bytes",
                      static_cast<int>(cls), size));
    // All bits of the bytes carry the value: a narrower precision or an
    // offset (legal HDF5, no event file's) would mask the numbers.
    if (h5_.H5Tget_precision(type.id) != 8 * size || h5_.H5Tget_offset(type.id) != 0)
      throw FormatError(info_.source, path,
                        fmt::format("a {}-byte type with {} bits of precision at bit offset {} (corrupt?)",
                                    size, h5_.H5Tget_precision(type.id), h5_.H5Tget_offset(type.id)));
    Id space(h5_.H5Dget_space(d.id), h5_.H5Sclose);
    const hssize_t points = h5_.H5Sget_simple_extent_npoints(space.id);
    uint64_t bytes = 0;
    if (points < 0 || __builtin_mul_overflow(static_cast<uint64_t>(points), size, &bytes))
      throw FormatError(info_.source, path, "unreadable or impossible extent");
    Id plist(h5_.H5Dget_create_plist(d.id), h5_.H5Pclose);
    switch (h5_.H5Pget_layout(plist.id)) {
      case H5D_COMPACT:  // stored in the object header, read with it
        return;
      case H5D_CONTIGUOUS:
        return check_contiguous(d, path, bytes);
      case H5D_CHUNKED:
        return check_chunks(d, plist, space, path, size);
      default:
        throw FormatError(info_.source, path,
                          "a layout other than compact, contiguous or chunked (virtual?)");
    }
  }

  void check_contiguous(const Id& d, const std::string& path, uint64_t bytes) {
    if (bytes == 0) return;
    const hsize_t stored = h5_.H5Dget_storage_size(d.id);
    const haddr_t at = h5_.H5Dget_offset(d.id);
    if (stored < bytes || at == HADDR_UNDEF)
      throw FormatError(
          info_.source, path,
          fmt::format("{} bytes of data declared, {} stored (never written, or corrupt)", bytes, stored));
    if (at > file_bytes_ || bytes > file_bytes_ - at)
      throw FormatError(
          info_.source, path,
          fmt::format("{} bytes of data at offset {} run past the end of the {}-byte file (truncated?)",
                      bytes, at, file_bytes_));
  }

  // Chunk sizes plausible, every chunk written, each inside the file with a
  // stored size its data can have (a lying chunk record is what made
  // libhdf5 1.10.8 read past its buffers).
  void check_chunks(const Id& d, const Id& plist, const Id& space, const std::string& path, size_t elem) {
    hsize_t dims[2] = {0, 0}, chunk[2] = {0, 0};
    const int rank = h5_.H5Sget_simple_extent_ndims(space.id);
    if (rank < 1 || rank > 2 || h5_.H5Pget_chunk(plist.id, 2, chunk) != rank ||
        h5_.H5Sget_simple_extent_dims(space.id, dims, nullptr) != rank)
      throw FormatError(info_.source, path, "unreadable chunk layout");
    uint64_t chunk_bytes = elem, expected = 1;
    for (int r = 0; r < rank; ++r) {
      if (chunk[r] == 0 || __builtin_mul_overflow(chunk_bytes, chunk[r], &chunk_bytes) ||
          __builtin_mul_overflow(expected, (dims[r] + chunk[r] - 1) / chunk[r], &expected))
        throw FormatError(info_.source, path, "impossible chunk dimensions");
    }
    if (chunk_bytes > kMaxChunkBytes)
      throw FormatError(
          info_.source, path,
          fmt::format("chunks of {} bytes: more than the {} an event file has", chunk_bytes, kMaxChunkBytes));
    hsize_t allocated = 0;
    if (h5_.H5Dget_num_chunks(d.id, space.id, &allocated) < 0 || allocated != expected)
      throw FormatError(info_.source, path,
                        fmt::format("{} of its {} chunks are in the file (never written, or corrupt)",
                                    allocated, expected));
    const bool filtered = h5_.H5Pget_nfilters(plist.id) > 0;
    // As many chunks as the file holds records of: bounded by its size.
    for (hsize_t r0 = 0; r0 < dims[0]; r0 += chunk[0])
      for (hsize_t r1 = 0; r1 < (rank == 2 ? dims[1] : 1); r1 += (rank == 2 ? chunk[1] : 1))
        check_chunk(d, path, {r0, r1}, chunk_bytes, filtered);
  }

  // Looked up as H5Dread looks it up (a B-tree search; the by-coordinate
  // info call scans the index instead, and finds chunks a damaged key hides
  // from the read, which then hands out fill-value zeros).
  void check_chunk(const Id& d, const std::string& path, std::array<hsize_t, 2> at, uint64_t chunk_bytes,
                   bool filtered) {
    hsize_t stored = 0;
    const std::string where = fmt::format("{}, chunk at element {}", path, at[0]);
    if (h5_.H5Dget_chunk_storage_size(d.id, at.data(), &stored) < 0 || stored == 0)
      throw FormatError(info_.source, where, "missing from the chunk index (corrupt?)");
    // Unfiltered: exactly the chunk; deflate: neither more than a little
    // above it nor less than its best ratio allows.
    const bool plausible =
        filtered ? stored <= chunk_bytes + chunk_bytes / 8 + 1024 && chunk_bytes <= stored * kMaxDeflateRatio
                 : stored == chunk_bytes;
    if (!plausible)
      throw FormatError(info_.source, where,
                        fmt::format("{} bytes stored for {} bytes of data{} (corrupt chunk record)", stored,
                                    chunk_bytes, filtered ? " compressed" : ""));
  }

  // /t_offset: one number (reading H5S_ALL of a longer dataset into one
  // int64 would overrun it), in us, within the range timestamps may have.
  int64_t read_t_offset() {
    const char* path = "/t_offset";
    Id d(h5_.H5Dopen2(file_.id, path, H5P_DEFAULT), h5_.H5Dclose);
    if (!d.ok()) throw FormatError(info_.source, path, "cannot open the dataset");
    check_dataset(d, path);
    Id space(h5_.H5Dget_space(d.id), h5_.H5Sclose);
    if (hssize_t n = h5_.H5Sget_simple_extent_npoints(space.id); n != 1)
      throw FormatError(info_.source, path, fmt::format("{} values, expected one (the offset in us)", n));
    int64_t v = 0;
    if (h5_.H5Dread(d.id, h5_.native_int64, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v) < 0)
      throw FormatError(info_.source, path, "cannot read the scalar");
    if (std::fabs(static_cast<double>(v)) > kMaxAbsUs)
      throw FormatError(info_.source, path,
                        fmt::format("t_offset {} us is beyond +-4.6e18 us (corrupt file?)", v));
    return v;
  }

  void read_size_attributes() {
    uint32_t wh[2] = {0, 0};
    const char* names[2] = {"width", "height"};
    for (int i = 0; i < 2; ++i) {
      for (const std::string& obj : {std::string("/"), group_.empty() ? std::string("/") : group_}) {
        if (h5_.H5Aexists_by_name(file_.id, obj.c_str(), names[i], H5P_DEFAULT) <= 0) continue;
        Id a(h5_.H5Aopen_by_name(file_.id, obj.c_str(), names[i], H5P_DEFAULT, H5P_DEFAULT), h5_.H5Aclose);
        if (a.ok()) read_size_attribute(a, obj, names[i], wh[i]);
      }
    }
    set_size_from_file(wh[0], wh[1]);
  }

  // One integer, read into one uint32 (more elements would overrun it).
  void read_size_attribute(const Id& a, const std::string& obj, const char* name, uint32_t& out) {
    Id space(h5_.H5Aget_space(a.id), h5_.H5Sclose);
    Id type(h5_.H5Aget_type(a.id), h5_.H5Tclose);
    const std::string where = fmt::format("attribute {} of {}", name, obj);
    if (h5_.H5Sget_simple_extent_npoints(space.id) != 1 || h5_.H5Tget_class(type.id) != H5T_INTEGER)
      throw FormatError(info_.source, where, "expected one integer (the sensor size in pixels)");
    if (h5_.H5Aread(a.id, h5_.native_uint32, &out) < 0)
      throw FormatError(info_.source, where, "cannot read it");
  }

  // Reads the next hyperslab of every column into the buffers.
  void load() {
    const hsize_t count = std::min(kChunk, total_ - next_);
    x_.resize(count);
    y_.resize(count);
    p_.resize(count);
    if (seconds_) tf_.resize(count);
    ti_.resize(seconds_ ? 0 : count);
    if (matrix_.ok())
      load_matrix(count);
    else {
      read_column(cols_[0], x_.data(), h5_.native_double, count);
      read_column(cols_[1], y_.data(), h5_.native_double, count);
      if (seconds_)
        read_column(cols_[2], tf_.data(), h5_.native_double, count);
      else
        read_column(cols_[2], ti_.data(), h5_.native_int64, count);
      read_column(cols_[3], p_.data(), h5_.native_double, count);
    }
    next_ += count;
    buf_len_ = static_cast<size_t>(count);
    buf_next_ = 0;
  }

  void read_column(const Id& d, void* dst, hid_t type, hsize_t count) {
    Id file_space(h5_.H5Dget_space(d.id), h5_.H5Sclose);
    hsize_t start = next_;
    h5_.H5Sselect_hyperslab(file_space.id, H5S_SELECT_SET, &start, nullptr, &count, nullptr);
    Id mem(h5_.H5Screate_simple(1, &count, nullptr), h5_.H5Sclose);
    if (h5_.H5Dread(d.id, type, mem.id, file_space.id, H5P_DEFAULT, dst) < 0)
      throw FormatError(info_.source, fmt::format("event {}", next_),
                        "cannot read the datasets (corrupt file?)");
  }

  void load_matrix(hsize_t count) {
    rows_.resize(count * 4);
    Id file_space(h5_.H5Dget_space(matrix_.id), h5_.H5Sclose);
    hsize_t start[2] = {next_, 0}, size[2] = {count, 4};
    h5_.H5Sselect_hyperslab(file_space.id, H5S_SELECT_SET, start, nullptr, size, nullptr);
    Id mem(h5_.H5Screate_simple(2, size, nullptr), h5_.H5Sclose);
    if (h5_.H5Dread(matrix_.id, h5_.native_double, mem.id, file_space.id, H5P_DEFAULT, rows_.data()) < 0)
      throw FormatError(info_.source, fmt::format("event {}", next_),
                        "cannot read the event array (corrupt file?)");
    tf_.resize(count);
    for (hsize_t i = 0; i < count; ++i) {
      x_[i] = rows_[4 * i];
      y_[i] = rows_[4 * i + 1];
      tf_[i] = rows_[4 * i + 2];
      p_[i] = rows_[4 * i + 3];
    }
    if (!seconds_) {
      ti_.resize(count);
      // Out-of-range values become INT64_MAX, which timestamp() rejects.
      for (hsize_t i = 0; i < count; ++i)
        ti_[i] = std::fabs(tf_[i]) <= kMaxAbsUs ? static_cast<int64_t>(tf_[i]) : INT64_MAX;
    }
  }

  const Hdf5Api& h5_;
  Id file_, matrix_;
  std::array<Id, 4> cols_;
  std::string group_;
  hsize_t total_ = 0, next_ = 0;
  uint64_t file_bytes_ = 0;  // the real size on disk, not what the superblock says
  bool seconds_ = false;
  int64_t t_offset_ = 0;
  std::vector<double> x_, y_, p_, tf_, rows_;
  std::vector<int64_t> ti_;
  size_t buf_len_ = 0, buf_next_ = 0;
};

}  // namespace

std::unique_ptr<EventReader> make_hdf5_reader(const std::string& path, const ReaderOptions& opts) {
  return std::make_unique<Hdf5Reader>(path, opts);
}

}  // namespace edflow::io
