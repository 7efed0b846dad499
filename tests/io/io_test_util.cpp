#include "tests/io/io_test_util.h"

#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace edflow::io::test {

TempDir::TempDir() {
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() /
          ("edflow_io_test_" + std::to_string(rd()) + std::to_string(rd()));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::vector<Event> read_all(EventReader& reader, size_t batch) {
  std::vector<Event> all, buf(batch);
  while (size_t n = reader.read(buf)) all.insert(all.end(), buf.begin(), buf.begin() + static_cast<long>(n));
  return all;
}

std::vector<Event> read_all(const std::string& path, const ReaderOptions& opts) {
  auto r = open_reader(path, opts);
  return read_all(*r);
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!f) throw std::runtime_error("cannot write " + path);
}

std::string read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string shared(const std::string& relative) { return std::string(EDFLOW_SHARED_DIR) + "/" + relative; }

std::string error_of(const std::string& path, const ReaderOptions& opts) {
  try {
    read_all(path, opts);
  } catch (const FormatError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace edflow::io::test
