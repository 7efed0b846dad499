// Text output for the text writers, plain or gzip (by a ".gz" ending), via
// zlib's gz* functions; errors become FormatError with the file name.
#pragma once
#include <string>
#include <string_view>

namespace edflow::io {

class TextSink {
 public:
  explicit TextSink(const std::string& path);
  ~TextSink();
  TextSink(const TextSink&) = delete;
  TextSink& operator=(const TextSink&) = delete;

  void write(std::string_view text);
  // Flushes and closes; a second call does nothing.
  void close();

 private:
  std::string path_;
  void* gz_ = nullptr;  // gzFile
};

}  // namespace edflow::io
