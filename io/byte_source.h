// Buffered binary input with byte offsets, for the binary readers. Holds one
// fixed-size buffer, so memory stays constant for any file length, and hands
// out views into it so hot loops decode in place without copies.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace edflow::io {

class ByteSource {
 public:
  explicit ByteSource(const std::string& path, size_t buffer_bytes = size_t{1} << 20);
  ~ByteSource();
  ByteSource(const ByteSource&) = delete;
  ByteSource& operator=(const ByteSource&) = delete;

  const std::string& path() const { return path_; }
  uint64_t size() const { return size_; }
  // File offset of the next unread byte.
  uint64_t offset() const { return buf_off_ + pos_; }
  uint64_t remaining() const { return size_ - offset(); }

  // Makes at least n bytes available (fewer only at the end of the file) and
  // returns everything buffered from the current position.
  std::span<const uint8_t> peek(size_t n);
  void consume(size_t n) { pos_ += n; }

  // Copies exactly n bytes; a short file throws FormatError ("truncated").
  void read_exact(void* dst, size_t n, const char* what);
  // Skips n bytes; throws FormatError if that passes the end of the file.
  void skip(uint64_t n, const char* what);
  void seek(uint64_t off);
  // One text line (LF or CRLF stripped), at most max_len bytes; false at EOF.
  bool read_line(std::string& line, size_t max_len = 65536);

  // True when the next bytes are a text line starting with lead: printable
  // up to a LF within max_len bytes. Header readers use it so that binary
  // data whose first byte happens to be '#' or '%' is not taken for a line.
  bool next_is_text_line(char lead, size_t max_len = 4096);

  // Throws FormatError(path, "offset <off>", what).
  [[noreturn]] void fail(uint64_t off, const std::string& what) const;

 private:
  void refill(size_t want);

  std::string path_;
  int fd_ = -1;
  uint64_t size_ = 0;
  std::vector<uint8_t> buf_;
  uint64_t buf_off_ = 0;  // file offset of buf_[0]
  size_t pos_ = 0;        // next unread byte in buf_
  size_t end_ = 0;        // bytes valid in buf_
};

}  // namespace edflow::io
