#include "io/binary_sink.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

#include "io/event_stream.h"

namespace edflow::io {

BinarySink::BinarySink(const std::string& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw FormatError(path, "", fmt::format("cannot create: {}", std::strerror(errno)));
  std::setvbuf(f_, nullptr, _IOFBF, 1 << 20);
}

BinarySink::~BinarySink() {
  try {
    close();
  } catch (...) {  // destructors must not throw; call close() to see errors
  }
}

void BinarySink::write(const void* data, size_t n) {
  if (!f_) throw FormatError(path_, "", "write after close");
  if (std::fwrite(data, 1, n, f_) != n)
    throw FormatError(path_, "", fmt::format("write error: {}", std::strerror(errno)));
}

void BinarySink::close() {
  if (!f_) return;
  int rc = std::fclose(f_);
  f_ = nullptr;
  if (rc != 0) throw FormatError(path_, "", fmt::format("error while closing: {}", std::strerror(errno)));
}

}  // namespace edflow::io
