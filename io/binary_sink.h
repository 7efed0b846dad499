// Buffered binary output for the binary writers; errors become FormatError
// with the file name (a full disk shows at close()).
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace edflow::io {

class BinarySink {
 public:
  explicit BinarySink(const std::string& path);
  ~BinarySink();
  BinarySink(const BinarySink&) = delete;
  BinarySink& operator=(const BinarySink&) = delete;

  void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }
  void write(const void* data, size_t n);
  void close();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
};

}  // namespace edflow::io
