#include "tests/support/spawn_tool.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace edflow::test {

Spawned spawn_edflow(const std::vector<std::string>& args, const SpawnOptions& opts) {
  const std::string tool = std::string(EDFLOW_BINARY_DIR) + "/edflow-vp";
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(tool.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return {};
  if (pid == 0) {
    if (opts.quiet) {
      std::freopen("/dev/null", "w", stdout);
      std::freopen("/dev/null", "w", stderr);
    }
    execv(tool.c_str(), argv.data());
    _exit(127);
  }
  Spawned out;
  bool signalled = opts.send_signal == 0;
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (done == pid) break;
    if (!signalled && out.wall_s >= opts.signal_after_s && (!opts.signal_when || opts.signal_when())) {
      kill(pid, opts.send_signal);
      signalled = true;
    }
    if (out.wall_s >= opts.limit_s) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      out.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status)) {
    out.exited = true;
    out.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    out.signal = WTERMSIG(status);
  }
  return out;
}

}  // namespace edflow::test
