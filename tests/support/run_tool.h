// The one way a test runs the edflow-vp binary as a user would (through the
// shell, so ARGS is what one types after the name):
//   run_tool: `edflow-vp ARGS 2>&1`, its exit code and everything it printed;
//   run_edflow: `edflow-vp run ARGS --quiet --report TMP`, the JSON report
//     (discarded JSON if the run wrote none); a non-zero exit is a test
//     failure naming the command and showing its output.
// A child to be signalled or timed out is tests/support/spawn_tool.h's.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace edflow::test {

struct ToolOutput {
  int code = -1;     // exit code; -1: it did not exit by itself (a signal)
  std::string text;  // stdout and stderr, interleaved as printed
};

ToolOutput run_tool(const std::string& args);

nlohmann::json run_edflow(const std::string& args);

}  // namespace edflow::test
