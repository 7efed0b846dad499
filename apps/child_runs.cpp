#include "apps/child_runs.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>

extern char** environ;

namespace edflow::app {

namespace fs = std::filesystem;

pid_t spawn_self(const std::vector<std::string>& args, const fs::path& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  // The child runs the parent's own binary (/proc/self/exe in the forked
  // child), even if a rebuild has replaced the file by that name since.
  const int rc = posix_spawn(&pid, "/proc/self/exe", &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(rc));
  return pid;
}

namespace {

void read_result(ChildRun& r) {
  std::ifstream in(r.report);
  r.result = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json(nlohmann::json::value_t::discarded);
  if (r.exit_code != 0) r.error = last_line(r.log);
}

}  // namespace

std::string last_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

size_t cores() { return static_cast<size_t>(std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN))); }

void run_children(std::vector<ChildRun*> runs, size_t parallel,
                  const std::function<void(ChildRun&)>& done, double timeout_s) {
  using clock = std::chrono::steady_clock;
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  parallel = std::max<size_t>(1, parallel);
  size_t next = 0;
  std::map<pid_t, std::pair<ChildRun*, clock::time_point>> running;
  while (next < runs.size() || !running.empty()) {
    while (running.size() < parallel && next < runs.size()) {
      ChildRun& r = *runs[next++];
      std::vector<std::string> args = {self, "run", "--quiet", "--report", r.report.string()};
      args.insert(args.end(), r.args.begin(), r.args.end());
      running[spawn_self(args, r.log)] = {&r, clock::now()};
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, timeout_s > 0 ? WNOHANG : 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    if (pid == 0) {  // none ended: kill the ones over time, look again shortly
      for (auto& [p, run] : running)
        if (std::chrono::duration<double>(clock::now() - run.second).count() > timeout_s && !run.first->timed_out)
          ::kill(p, SIGKILL), run.first->timed_out = true;
      ::usleep(20000);
      continue;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    ChildRun& r = *it->second.first;
    r.wall_s = std::chrono::duration<double>(clock::now() - it->second.second).count();
    running.erase(it);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    read_result(r);
    if (r.timed_out) r.error = "timed out after " + std::to_string(static_cast<int>(timeout_s)) + " s (killed)";
    done(r);
  }
}

}  // namespace edflow::app
