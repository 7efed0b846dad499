#include "tests/support/isolated.h"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <sys/wait.h>
#include <unistd.h>

namespace edflow::test {

static void write_all(int fd, const std::string& s) {
  size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = write(fd, s.data() + off, s.size() - off);
    if (n <= 0) return;
    off += static_cast<size_t>(n);
  }
}

IsolatedResult run_isolated(const std::function<nlohmann::json()>& body, unsigned timeout_s) {
  int fds[2];
  if (pipe(fds) != 0) return {false, "pipe failed", {}};
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return {false, "fork failed", {}};
  if (pid == 0) {
    close(fds[0]);
    alarm(timeout_s);
    int code = 0;
    std::string out;
    try {
      out = nlohmann::json{{"ok", true}, {"value", body()}}.dump();
    } catch (const std::exception& e) {
      out = nlohmann::json{{"ok", false}, {"error", std::string("exception: ") + e.what()}}.dump();
      code = 3;
    }
    write_all(fds[1], out);
    close(fds[1]);
    std::fflush(nullptr);
    _exit(code);
  }
  close(fds[1]);
  std::string data;
  char buf[65536];
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof buf)) > 0) data.append(buf, static_cast<size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status))
    return {false, std::string("child killed by signal ") + strsignal(WTERMSIG(status)) +
                       (WTERMSIG(status) == SIGALRM ? " (timeout)" : ""), {}};
  if (data.empty()) return {false, "child exited with status " + std::to_string(WEXITSTATUS(status)) + " and no result", {}};
  auto j = nlohmann::json::parse(data, nullptr, false);
  if (j.is_discarded()) return {false, "child returned unparsable output", {}};
  if (!j.value("ok", false)) return {false, j.value("error", std::string("child failed")), {}};
  return {true, "", j["value"]};
}

}  // namespace edflow::test
