#include "tests/outputs/command_runner.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace edflow::test {


// EDFLOW_VP overrides the binary (e.g. to show a test fails on another build).
std::string vp_binary() {
  const char* v = std::getenv("EDFLOW_VP");
  return v && *v ? v : std::string(EDFLOW_BINARY_DIR) + "/edflow-vp";
}

CommandResult run_vp(const std::string& args, const std::string& prefix, int timeout_s) {
  const fs::path err = fs::temp_directory_path() / ("edflow_vp_err_" + std::to_string(::getpid()));
  const std::string cmd = prefix + " timeout -s KILL " + std::to_string(timeout_s) + " " +
                          vp_binary() + " " + args + " 2> " + err.string();
  const int status = std::system(("sh -c '" + cmd + "'").c_str());
  CommandResult r;
  r.err = slurp(err.string());
  fs::remove(err);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

ScratchDir::ScratchDir() {
  const auto* t = ::testing::UnitTest::GetInstance()->current_test_info();
  path = fs::temp_directory_path() / ("edflow_outputs_" + std::to_string(::getpid()) + "_" + t->name());
  fs::remove_all(path);
  fs::create_directories(path);
}

ScratchDir::~ScratchDir() { fs::remove_all(path); }

size_t ScratchDir::entries() const {
  return static_cast<size_t>(std::distance(fs::directory_iterator(path), fs::directory_iterator()));
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void put(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

}  // namespace edflow::test
