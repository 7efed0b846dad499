#include "tests/support/run_tool.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace edflow::test {

ToolOutput run_tool(const std::string& args) {
  const std::string cmd = std::string(EDFLOW_BINARY_DIR) + "/edflow-vp " + args + " 2>&1";
  ToolOutput out;
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) {
    out.text = "popen failed: " + cmd;
    return out;
  }
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) out.text.append(buf, n);
  const int status = ::pclose(p);
  if (status != -1 && WIFEXITED(status)) out.code = WEXITSTATUS(status);
  return out;
}

nlohmann::json run_edflow(const std::string& args) {
  namespace fs = std::filesystem;
  static int serial = 0;
  const fs::path report = fs::temp_directory_path() /
                          ("edflow_run_" + std::to_string(::getpid()) + "_" + std::to_string(serial++) + ".json");
  const std::string run_args = "run --quiet --report " + report.string() + " " + args;
  const ToolOutput o = run_tool(run_args);
  EXPECT_EQ(o.code, 0) << "edflow-vp " << run_args << "\n" << o.text;
  std::ifstream f(report);
  nlohmann::json j = nlohmann::json::parse(f, nullptr, false);
  fs::remove(report);
  return j;
}

}  // namespace edflow::test
