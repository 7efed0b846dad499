// Runs edflow-vp through the shell as a user would (so `ulimit`, traps and
// kill work as they do for a user) and returns the exit code and stderr:
// tests/support/run_tool.h's run_tool with a shell prefix, a time limit and
// stderr only.
#pragma once
#include <filesystem>
#include <string>

#include "tests/support/run_tool.h"

namespace edflow::test {

struct CommandResult {
  int code = -1;    // exit code, 128 + signal if killed
  std::string err;  // what it printed on stderr
};

// `PREFIX edflow-vp ARGS`: prefix is shell text run first (e.g.
// "ulimit -f 64;"); the command is killed after timeout_s.
CommandResult run_vp(const std::string& args, const std::string& prefix = "", int timeout_s = 120);

// A fresh folder per test, removed with what is in it.
struct ScratchDir {
  ScratchDir();
  ~ScratchDir();
  std::string file(const std::string& name) const { return (path / name).string(); }
  size_t entries() const;
  std::filesystem::path path;
};

std::string slurp(const std::string& path);
void put(const std::string& path, const std::string& bytes);
// The shared recordings (inline: set before any test file's own constants).
inline const std::string kData = std::string(EDFLOW_SHARED_DIR) + "/data";

}  // namespace edflow::test
