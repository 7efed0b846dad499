#include "io/line_source.h"

#include <fmt/format.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>

#include "io/event_stream.h"

namespace edflow::io {

namespace {
constexpr size_t kBufferBytes = size_t{1} << 20;  // also the longest line accepted
}

LineSource::LineSource(const std::string& path) : path_(path), buf_(kBufferBytes) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw FormatError(path, "", fmt::format("cannot open: {}", std::strerror(errno)));
  gzbuffer(f, 256 * 1024);
  gz_ = f;
}

LineSource::~LineSource() {
  if (gz_) gzclose(static_cast<gzFile>(gz_));
}

bool LineSource::fill() {
  if (eof_) return false;
  std::memmove(buf_.data(), buf_.data() + pos_, end_ - pos_);
  end_ -= pos_;
  pos_ = 0;
  if (end_ == buf_.size()) {
    ++line_no_;
    fail(fmt::format("line longer than {} bytes", buf_.size()));
  }
  auto f = static_cast<gzFile>(gz_);
  int got = gzread(f, buf_.data() + end_, static_cast<unsigned>(buf_.size() - end_));
  int code = Z_OK;
  const char* msg = gzerror(f, &code);
  // Z_BUF_ERROR at the end means the gzip stream was cut short (zlib manual).
  if (got < 0 || (got == 0 && code == Z_BUF_ERROR))
    throw FormatError(path_, fmt::format("line {}", line_no_ + 1),
                      fmt::format("cannot decompress ({}): the file is truncated or corrupt",
                                  msg && *msg ? msg : "read error"));
  if (got == 0) {
    eof_ = true;
    return false;
  }
  end_ += static_cast<size_t>(got);
  return true;
}

bool LineSource::next(std::string_view& line) {
  for (;;) {
    const char* start = buf_.data() + pos_;
    const void* nl = std::memchr(start, '\n', end_ - pos_);
    if (nl) {
      size_t len = static_cast<size_t>(static_cast<const char*>(nl) - start);
      pos_ += len + 1;
      if (len > 0 && start[len - 1] == '\r') --len;
      line = {start, len};
      ++line_no_;
      return true;
    }
    if (!fill()) break;
  }
  if (pos_ == end_) return false;
  // Last line without a final newline.
  const char* start = buf_.data() + pos_;
  size_t len = end_ - pos_;
  pos_ = end_;
  if (start[len - 1] == '\r') --len;
  line = {start, len};
  ++line_no_;
  return true;
}

void LineSource::fail(const std::string& what) const {
  throw FormatError(path_, fmt::format("line {}", line_no_), what);
}

}  // namespace edflow::io
