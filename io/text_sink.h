// Text output for the text writers, plain or gzip (by a ".gz" ending, via
// zlib's gz* functions), written whole or not at all (common/output_file.h):
// close() puts the finished file in place; a sink destroyed without close()
// (an error) leaves no file. Errors become FormatError with the file name.
#pragma once
#include <string>
#include <string_view>

#include "common/output_file.h"

namespace edflow::io {

class TextSink {
 public:
  explicit TextSink(const std::string& path);
  ~TextSink();
  TextSink(const TextSink&) = delete;
  TextSink& operator=(const TextSink&) = delete;

  void write(std::string_view text);
  // Flushes and puts the file in place; a second call does nothing.
  void close();

 private:
  output::OutputFile out_;
  void* gz_ = nullptr;  // gzFile over a duplicate of out_'s descriptor, for .gz
  bool closed_ = false;
};

}  // namespace edflow::io
