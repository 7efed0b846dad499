#include "tests/support/run_tool.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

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

namespace {

namespace fs = std::filesystem;

fs::path temp_path(const char* ext) {
  static int serial = 0;
  return fs::temp_directory_path() /
         ("edflow_run_" + std::to_string(::getpid()) + "_" + std::to_string(serial++) + ext);
}

// The file's bytes (empty if absent), and the file removed.
std::string take(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::string s{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
  fs::remove(p);
  return s;
}

}  // namespace

nlohmann::json run_edflow(const std::string& args) {
  const fs::path report = temp_path(".json");
  const std::string run_args = "run --quiet --report " + report.string() + " " + args;
  const ToolOutput o = run_tool(run_args);
  EXPECT_EQ(o.code, 0) << "edflow-vp " << run_args << "\n" << o.text;
  std::ifstream f(report);
  nlohmann::json j = nlohmann::json::parse(f, nullptr, false);
  fs::remove(report);
  return j;
}

RunOutputs run_outputs(const std::string& args) {
  const fs::path report = temp_path(".json"), rows = temp_path(".rows"), host = temp_path(".aedat4");
  const ToolOutput o = run_tool("run --quiet --report " + report.string() + " --rows " + rows.string() +
                                " --host-output " + host.string() + " " + args);
  RunOutputs out;
  out.code = o.code;
  out.text = o.text;
  out.report = nlohmann::json::parse(take(report), nullptr, false);
  out.rows = take(rows);
  out.host = take(host);
  return out;
}

}  // namespace edflow::test
