// Child `edflow-vp run` processes, several at a time: what sweep and
// fifo-size share. SystemC elaborates once per process, so every
// configuration is its own child; each writes its JSON report and its log
// (stdout and stderr) to files the parent reads when the child ends.
#pragma once
#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace edflow::app {

struct ChildRun {
  std::vector<std::string> args;  // after `edflow-vp run --quiet --report REPORT`
  std::filesystem::path report, log;
  int exit_code = -1;             // 128 + signal when killed
  nlohmann::json result;          // the report, or discarded JSON if it wrote none
  std::string error;              // the log's last line when the run failed
  double wall_s = 0;              // as the parent saw it
  bool timed_out = false;
};

// Runs every child, `parallel` at a time, calling done(run) as each ends
// (in the parent, in the order they end). A child still running after
// timeout_s (0: no limit) is killed and fails with "timed out".
void run_children(std::vector<ChildRun*> runs, size_t parallel,
                  const std::function<void(ChildRun&)>& done, double timeout_s = 0);

// The cores (the default of --jobs).
size_t cores();

// The last non-empty line of a file: a failed child's message.
std::string last_line(const std::filesystem::path& p);

// Starts this binary again (/proc/self/exe, so a rebuild since does not
// matter) with args (args[0] its name), stdout and stderr into log.
// Throws std::runtime_error when it cannot start.
pid_t spawn_self(const std::vector<std::string>& args, const std::filesystem::path& log);

}  // namespace edflow::app
