// What the picture tests share: the tool, the shared recordings, a fresh
// folder per test, and a command's exit status with its stderr.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace edflow::test {

inline const std::string kTool = std::string(EDFLOW_BINARY_DIR) + "/edflow-vp";
inline const std::string kSample = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";

inline std::string text_of(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A folder of its own, removed at the end.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / ("edflow_pictures_" + std::to_string(::getpid()) + "_" + name)) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string operator/(const std::string& f) const { return (path / f).string(); }
};

// Exit status of `command`, its stderr in *err.
inline int run_command(const std::string& command, const TempDir& dir, std::string* err = nullptr) {
  const std::string err_file = dir / "stderr.txt";
  const int rc = std::system((command + " > /dev/null 2> " + err_file).c_str());
  if (err) *err = text_of(err_file);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace edflow::test
