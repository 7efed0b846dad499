// Helpers for the I/O tests: a temporary directory per test, reading a whole
// stream, writing crafted bytes.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "io/event_stream.h"

namespace edflow::io::test {

// A fresh directory, removed with everything in it at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

std::vector<Event> read_all(EventReader& reader, size_t batch = 4096);
std::vector<Event> read_all(const std::string& path, const ReaderOptions& opts = {});
// The FormatError message reading `path` gives, or "no error".
std::string error_of(const std::string& path, const ReaderOptions& opts = {});
void write_bytes(const std::string& path, const std::string& bytes);
std::string read_bytes(const std::string& path);
// The golden CSV (relative timestamps) from the shared folder.
std::string shared(const std::string& relative);

}  // namespace edflow::io::test
