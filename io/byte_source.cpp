#include "io/byte_source.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "io/event_stream.h"

namespace edflow::io {

ByteSource::ByteSource(const std::string& path, size_t buffer_bytes) : path_(path), buf_(buffer_bytes) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw FormatError(path, "", fmt::format("cannot open: {}", std::strerror(errno)));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw FormatError(path, "", "not a regular file");
  }
  size_ = static_cast<uint64_t>(st.st_size);
  ::posix_fadvise(fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
}

ByteSource::~ByteSource() {
  if (fd_ >= 0) ::close(fd_);
}

void ByteSource::refill(size_t want) {
  // Keep the unread tail, then fill the rest of the buffer.
  if (pos_ > 0) {
    std::memmove(buf_.data(), buf_.data() + pos_, end_ - pos_);
    buf_off_ += pos_;
    end_ -= pos_;
    pos_ = 0;
  }
  if (want > buf_.size()) buf_.resize(want);
  while (end_ < buf_.size()) {
    ssize_t got = ::read(fd_, buf_.data() + end_, buf_.size() - end_);
    if (got < 0) {
      if (errno == EINTR) continue;
      fail(offset(), fmt::format("read error: {}", std::strerror(errno)));
    }
    if (got == 0) break;
    end_ += static_cast<size_t>(got);
    if (end_ >= want) break;
  }
}

std::span<const uint8_t> ByteSource::peek(size_t n) {
  if (end_ - pos_ < n) refill(n);
  return {buf_.data() + pos_, end_ - pos_};
}

void ByteSource::read_exact(void* dst, size_t n, const char* what) {
  uint64_t at = offset();
  auto* out = static_cast<uint8_t*>(dst);
  while (n > 0) {
    auto avail = peek(std::min(n, buf_.size()));
    if (avail.empty())
      fail(at, fmt::format("truncated: {} needs {} more bytes, the file ends at {}", what, n, size_));
    size_t take = std::min(n, avail.size());
    std::memcpy(out, avail.data(), take);
    consume(take);
    out += take;
    n -= take;
  }
}

void ByteSource::skip(uint64_t n, const char* what) {
  if (n > remaining())
    fail(offset(), fmt::format("truncated: {} needs {} bytes, only {} remain", what, n, remaining()));
  seek(offset() + n);
}

void ByteSource::seek(uint64_t off) {
  if (off >= buf_off_ && off <= buf_off_ + end_) {
    pos_ = static_cast<size_t>(off - buf_off_);
    return;
  }
  if (::lseek(fd_, static_cast<off_t>(off), SEEK_SET) < 0)
    fail(off, fmt::format("seek error: {}", std::strerror(errno)));
  buf_off_ = off;
  pos_ = end_ = 0;
}

bool ByteSource::read_line(std::string& line, size_t max_len) {
  line.clear();
  uint64_t at = offset();
  for (;;) {
    auto avail = peek(1);
    if (avail.empty()) return !line.empty();
    const void* nl = std::memchr(avail.data(), '\n', avail.size());
    size_t take = nl ? static_cast<size_t>(static_cast<const uint8_t*>(nl) - avail.data()) : avail.size();
    line.append(reinterpret_cast<const char*>(avail.data()), take);
    consume(take + (nl ? 1 : 0));
    if (line.size() > max_len) fail(at, fmt::format("header line longer than {} bytes", max_len));
    if (nl) break;
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

bool ByteSource::next_is_text_line(char lead, size_t max_len) {
  auto buf = peek(max_len);
  if (buf.empty() || buf[0] != static_cast<uint8_t>(lead)) return false;
  for (size_t i = 1; i < std::min(buf.size(), max_len); ++i) {
    const uint8_t c = buf[i];
    if (c == '\n') return true;
    if (c != '\r' && c != '\t' && (c < 0x20 || c > 0x7E)) return false;
  }
  return false;
}

void ByteSource::fail(uint64_t off, const std::string& what) const {
  throw FormatError(path_, fmt::format("offset {}", off), what);
}

}  // namespace edflow::io
