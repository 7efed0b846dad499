#include "fuzz/fuzz_input.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace edflow::fuzz {

namespace {

// Made once, never freed: the exit handler that removes it runs after the
// static destructors.
const std::filesystem::path& folder() {
  static const auto* dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    auto* d = new std::filesystem::path(std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
                                        ("edflow-fuzz-" + std::to_string(::getpid())));
    std::filesystem::create_directories(*d);
    // libFuzzer ends with exit() (but _exit after a crash, leaving the input).
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(folder(), ec);
    });
    return d;
  }();
  return *dir;
}

}  // namespace

const std::string& write_input(const uint8_t* data, size_t size, const std::string& ending) {
  static std::string path;
  path = (folder() / ("input" + ending)).string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || (size && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(path.c_str());
    std::abort();  // the machine, not the input: stop rather than fuzz nothing
  }
  return path;
}

void broken(const std::string& what) {
  std::string shown;  // inputs hold any byte: control bytes and NUL as \xNN
  for (unsigned char c : what) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02x", c);
    shown += c < 0x20 || c == 0x7f ? std::string(hex) : std::string(1, static_cast<char>(c));
  }
  std::fprintf(stderr, "broken promise: %s\n", shown.c_str());
  std::abort();
}

}  // namespace edflow::fuzz
