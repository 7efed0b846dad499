// Runs the edflow-vp binary as a child process with a wall-clock limit, and
// optionally sends it a signal after a delay or once a condition holds: for
// tests of how runs end (signals, watchdog, inputs that could block, a
// killed sweep). A child still running at
// the limit is killed (SIGKILL) and reported as such, so a hang fails the
// test instead of stalling it.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace edflow::test {

struct Spawned {
  bool exited = false;    // ended by itself (exit_code valid)
  int exit_code = -1;
  int signal = 0;         // the signal that ended it, if any
  bool timed_out = false; // killed at the limit
  double wall_s = 0;      // how long it ran
};

struct SpawnOptions {
  double limit_s = 60;   // wall-clock limit
  int send_signal = 0;   // sent once after signal_after_s (0: none)
  double signal_after_s = 0;
  // If set, send_signal waits (past signal_after_s) until this says so
  // (asked every 5 ms), e.g. "3 results written".
  // {}: options written {.limit_s = 30} stay free of -Wmissing-field-initializers.
  std::function<bool()> signal_when{};
  bool quiet = false;    // the child's stdout and stderr to /dev/null
};

// `args` after the binary's name, e.g. {"run", "--generate", "row"}.
Spawned spawn_edflow(const std::vector<std::string>& args, const SpawnOptions& opts = {});

}  // namespace edflow::test
