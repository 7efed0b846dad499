// Runs the edflow-vp binary as a child process with a wall-clock limit, and
// optionally sends it a signal after a delay: for tests of how runs end
// (signals, watchdog, inputs that could block). A child still running at
// the limit is killed (SIGKILL) and reported as such, so a hang fails the
// test instead of stalling it.
#pragma once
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
};

// `args` after the binary's name, e.g. {"run", "--generate", "row"}.
Spawned spawn_edflow(const std::vector<std::string>& args, const SpawnOptions& opts = {});

}  // namespace edflow::test
