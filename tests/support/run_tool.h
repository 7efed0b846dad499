// The one way a test runs the edflow-vp binary as a user would (through the
// shell, so ARGS is what one types after the name, redirections included):
//   run_tool: `edflow-vp ARGS 2>&1`, its exit code and everything it printed;
//     with ToolOptions, a shell prefix run first (`ulimit -f 8;`), a time
//     limit, or only stderr captured (stdout left to ARGS' redirections);
//   run_edflow: `edflow-vp run ARGS --quiet --report TMP`, the JSON report
//     (discarded JSON if the run wrote none); a non-zero exit is a test
//     failure naming the command and showing its output;
//   run_outputs: `edflow-vp run ARGS --quiet --report R --rows W --host-output H`,
//     its exit code, report, the bytes of the rows and host files and what it
//     printed (for tests that compare per-event outputs between runs).
// EDFLOW_VP, if set, names the binary instead of the build's (to show that a
// test fails on another build). A child to be signalled or watched while it
// runs is tests/support/spawn_tool.h's.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace edflow::test {

struct ToolOutput {
  int code = -1;     // exit code; 128 + the signal that ended it (the shell's way)
  std::string text;  // stdout and stderr, interleaved as printed (stderr only if asked)
};

struct ToolOptions {
  std::string shell_prefix;  // shell text run first in the same shell ("ulimit -f 64;")
  int timeout_s = 0;         // > 0: killed (SIGKILL, code 137) after this long
  bool stderr_only = false;  // capture stderr only; stdout goes where ARGS sends it
};

std::string vp_binary();  // $EDFLOW_VP, else the build's edflow-vp

ToolOutput run_tool(const std::string& args, const ToolOptions& options = {});

nlohmann::json run_edflow(const std::string& args);

struct RunOutputs {
  int code = -1;
  nlohmann::json report;   // discarded JSON if the run wrote none
  std::string rows, host;  // the files' bytes, empty if not written
  std::string text;        // stdout and stderr
};

RunOutputs run_outputs(const std::string& args);

}  // namespace edflow::test
