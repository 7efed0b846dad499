// The one way a test runs the edflow-vp binary as a user would (through the
// shell, so ARGS is what one types after the name):
//   run_tool: `edflow-vp ARGS 2>&1`, its exit code and everything it printed;
//   run_edflow: `edflow-vp run ARGS --quiet --report TMP`, the JSON report
//     (discarded JSON if the run wrote none); a non-zero exit is a test
//     failure naming the command and showing its output;
//   run_outputs: `edflow-vp run ARGS --quiet --report R --rows W --host-output H`,
//     its exit code, report, the bytes of the rows and host files and what it
//     printed (for tests that compare per-event outputs between runs).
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

struct RunOutputs {
  int code = -1;
  nlohmann::json report;   // discarded JSON if the run wrote none
  std::string rows, host;  // the files' bytes, empty if not written
  std::string text;        // stdout and stderr
};

RunOutputs run_outputs(const std::string& args);

}  // namespace edflow::test
