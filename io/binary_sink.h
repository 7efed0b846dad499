// Buffered binary output for the binary writers, written whole or not at
// all (common/output_file.h): close() puts the finished file in place; a
// sink destroyed without close() (an error) leaves no file. Errors become
// FormatError with the file name.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "common/output_file.h"

namespace edflow::io {

class BinarySink {
 public:
  explicit BinarySink(const std::string& path);
  BinarySink(const BinarySink&) = delete;
  BinarySink& operator=(const BinarySink&) = delete;

  void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }
  void write(const void* data, size_t n);
  // Flushes and puts the file in place; a second call does nothing.
  void close();
  const std::string& path() const { return out_.path(); }

 private:
  output::OutputFile out_;
};

}  // namespace edflow::io
