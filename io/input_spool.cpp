#include "io/input_spool.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace edflow::io {

namespace {

std::runtime_error failure(const std::string& path, const std::string& what) {
  return std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}

// Copies everything from `from` (an open descriptor) to a new file `to`.
void copy_all(int from, const std::string& path, const std::string& to) {
  const int out = ::open(to.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (out < 0) throw failure(to, "cannot create the copy of the input");
  std::vector<char> buf(1 << 16);
  for (;;) {
    const ssize_t n = ::read(from, buf.data(), buf.size());
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(out);
      throw failure(path, "cannot read");
    }
    for (ssize_t off = 0; off < n;) {
      const ssize_t w = ::write(out, buf.data() + off, static_cast<size_t>(n - off));
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        ::close(out);
        throw failure(to, "cannot write the copy of the input");
      }
      off += w;
    }
  }
  if (::close(out) != 0) throw failure(to, "cannot write the copy of the input");
}

}  // namespace

InputSpool::InputSpool(const std::string& path) : read_from_(path) {
  struct stat st = {};
  // A path that does not exist or is a regular file (or a directory, refused
  // by the reader) is left to the reader and its messages.
  if (::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode) || S_ISDIR(st.st_mode)) return;
  const int in = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) throw failure(path, "cannot open");
  std::string tmpl = (std::filesystem::temp_directory_path() / "edflow-vp-input-XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) {
    ::close(in);
    throw failure(tmpl, "cannot create a folder for the copy of the input");
  }
  dir_ = tmpl;
  // The same name: the readers' messages name the file the user gave.
  read_from_ = (std::filesystem::path(dir_) / std::filesystem::path(path).filename()).string();
  try {
    copy_all(in, path, read_from_);
  } catch (...) {
    ::close(in);
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
    throw;
  }
  ::close(in);
}

InputSpool::~InputSpool() {
  if (dir_.empty()) return;
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

}  // namespace edflow::io
