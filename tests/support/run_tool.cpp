#include "tests/support/run_tool.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

namespace edflow::test {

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

// A wait status as the shell reports it: the exit code, or 128 + signal.
int exit_code(int status) {
  if (status == -1) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

std::string vp_binary() {
  const char* v = std::getenv("EDFLOW_VP");
  return v && *v ? v : std::string(EDFLOW_BINARY_DIR) + "/edflow-vp";
}

ToolOutput run_tool(const std::string& args, const ToolOptions& o) {
  std::string cmd = o.shell_prefix + " ";
  if (o.timeout_s > 0) cmd += "timeout -s KILL " + std::to_string(o.timeout_s) + " ";
  cmd += vp_binary() + " " + args;
  ToolOutput out;
  if (o.stderr_only) {
    const fs::path err = temp_path(".err");
    out.code = exit_code(std::system((cmd + " 2> " + err.string()).c_str()));
    out.text = take(err);
    return out;
  }
  cmd += " 2>&1";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) {
    out.text = "popen failed: " + cmd;
    return out;
  }
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) out.text.append(buf, n);
  out.code = exit_code(::pclose(p));
  return out;
}

nlohmann::json run_edflow(const std::string& args) {
  const fs::path report = temp_path(".json");
  const std::string run_args = "run --quiet --report " + report.string() + " " + args;
  const ToolOutput o = run_tool(run_args);
  EXPECT_EQ(o.code, 0) << "edflow-vp " << run_args << "\n" << o.text;
  return nlohmann::json::parse(take(report), nullptr, false);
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
