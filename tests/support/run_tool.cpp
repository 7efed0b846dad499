#include "tests/support/run_tool.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

namespace edflow::test {

nlohmann::json run_edflow(const std::string& args) {
  namespace fs = std::filesystem;
  static int serial = 0;
  const fs::path report = fs::temp_directory_path() /
                          ("edflow_run_" + std::to_string(::getpid()) + "_" + std::to_string(serial++) + ".json");
  const std::string cmd = std::string(EDFLOW_BINARY_DIR) + "/edflow-vp run --quiet --report " +
                          report.string() + " " + args;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream f(report);
  nlohmann::json j = nlohmann::json::parse(f, nullptr, false);
  fs::remove(report);
  return j;
}

}  // namespace edflow::test
