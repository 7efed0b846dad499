#include "tests/outputs/command_runner.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace edflow::test {

CommandResult run_vp(const std::string& args, const std::string& prefix, int timeout_s) {
  ToolOptions o;
  o.shell_prefix = prefix;
  o.timeout_s = timeout_s;
  o.stderr_only = true;
  const ToolOutput out = run_tool(args, o);
  return {out.code, out.text};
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
