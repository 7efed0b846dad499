// Line-by-line text input for the text readers (RPG text, CSV), through
// zlib's gz* functions so that plain and gzip-compressed files read alike.
// One fixed buffer: constant memory for any file length.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace edflow::io {

class LineSource {
 public:
  explicit LineSource(const std::string& path);
  ~LineSource();
  LineSource(const LineSource&) = delete;
  LineSource& operator=(const LineSource&) = delete;

  // The next line without its LF or CRLF; false at the end of the input.
  // The view stays valid until the next call.
  bool next(std::string_view& line);
  // 1-based number of the line last returned.
  uint64_t line_number() const { return line_no_; }
  const std::string& path() const { return path_; }
  // Throws FormatError(path, "line <n>", what) for the line last returned.
  [[noreturn]] void fail(const std::string& what) const;

 private:
  bool fill();

  std::string path_;
  void* gz_ = nullptr;  // gzFile, kept opaque so zlib.h stays out of the header
  std::vector<char> buf_;
  size_t pos_ = 0, end_ = 0;
  bool eof_ = false;
  uint64_t line_no_ = 0;
};

}  // namespace edflow::io
