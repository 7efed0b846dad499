#include "apps/sweep/runner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <openssl/evp.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include <fmt/format.h>

#include "apps/child_runs.h"
#include "common/output_file.h"
#include "sim/report.h"

extern char** environ;

namespace edflow::sweep {
namespace {

using nlohmann::json;

// Flags whose value is a file the run reads: the key holds its content.
const std::set<std::string> kFileFlags = {"--input", "--config", "--script", "--usb-control", "--sd-file"};



int wait_exit(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string eta_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}h{:02}m", s / 3600, s / 60 % 60) : fmt::format("{}m{:02}s", s / 60, s % 60);
}

}  // namespace

std::string sha256_text(const std::string& text) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  EVP_Digest(text.data(), text.size(), md, &n, EVP_sha256(), nullptr);
  std::string hex;
  for (unsigned int i = 0; i < n; ++i) hex += fmt::format("{:02x}", md[i]);
  return hex;
}

std::string run_key(const RunSpec& spec, const std::string& tool_version) {
  std::vector<std::pair<std::string, std::string>> canon;
  for (const auto& [flag, value] : spec.args)
    canon.emplace_back(flag, kFileFlags.count(flag) ? "sha256:" + edflow::sim::sha256_file(value) : value);
  std::sort(canon.begin(), canon.end());
  return sha256_text(json({{"args", canon}, {"tool", tool_version}}).dump());
}

fs::path result_path(const fs::path& dir, const std::string& key) { return dir / (key + ".json"); }

bool have_result(const fs::path& dir, const std::string& key) { return fs::exists(result_path(dir, key)); }

std::string self_path() { return fs::read_symlink("/proc/self/exe").string(); }

Child start_run(const std::string& self, const RunSpec& spec, const fs::path& dir, const std::string& key) {
  Child c;
  const std::string tag = fmt::format(".{}.{}", key.substr(0, 16), ::getpid());
  c.report = dir / (tag + ".run.json");
  c.log = dir / (tag + ".log");
  std::vector<std::string> argv = {self, "run", "--quiet", "--report", c.report.string()};
  for (const auto& [flag, value] : spec.args) {
    argv.push_back(flag);
    if (!value.empty()) argv.push_back(value);
  }
  c.pid = edflow::app::spawn_self(argv, c.log);
  return c;
}

json finish_run(const Child& c, int exit_code, const RunSpec& spec, const fs::path& dir, const std::string& key) {
  std::ifstream in(c.report);
  json report = in ? json::parse(in, nullptr, false) : json();
  const bool have = !report.is_discarded() && report.is_object() && report.contains("run");
  json result = {{"key", key}, {"args", spec.args}, {"columns", spec.columns}, {"exit_code", exit_code}};
  if (exit_code != 0) result["error"] = edflow::app::last_line(c.log);
  result["report"] = have ? report : json();
  // An interrupted run (Ctrl-C: exit 130; a signal, e.g. Slurm's time limit)
  // is not a result: the next sweep runs it again.
  if (exit_code < 128) output::write_file(result_path(dir, key).string(), result.dump(1) + "\n", false);
  std::error_code ec;
  fs::remove(c.report, ec);
  fs::remove(c.log, ec);
  return result;
}

json run_one(const std::string& self, const RunSpec& spec, const fs::path& dir, const std::string& key) {
  const Child c = start_run(self, spec, dir, key);
  return finish_run(c, wait_exit(c.pid), spec, dir, key);
}

json read_result(const fs::path& dir, const std::string& key) {
  std::ifstream in(result_path(dir, key));
  json j = in ? json::parse(in, nullptr, false) : json();
  if (j.is_discarded() || !j.is_object())
    throw std::runtime_error("result " + result_path(dir, key).string() + " is not valid JSON");
  return j;
}

PoolStats run_pool(const std::string& self, const std::vector<RunSpec>& specs, const std::vector<std::string>& keys,
                   const fs::path& dir, size_t jobs, bool quiet) {
  PoolStats st;
  std::vector<size_t> todo;
  std::set<std::string> scheduled;  // two equal configurations run once
  for (size_t i = 0; i < specs.size(); ++i) {
    if (have_result(dir, keys[i])) ++st.reused;
    else if (scheduled.insert(keys[i]).second) todo.push_back(i);
  }
  if (!quiet)
    std::cerr << fmt::format("sweep: {} runs, {} already in {}, {} to run\n", specs.size(), st.reused,
                             dir.string(), todo.size());
  const auto t0 = std::chrono::steady_clock::now();
  std::map<pid_t, std::pair<size_t, Child>> running;
  size_t next = 0;
  while (st.ran < todo.size()) {
    while (running.size() < jobs && next < todo.size()) {
      const size_t i = todo[next++];
      Child c = start_run(self, specs[i], dir, keys[i]);
      running.emplace(c.pid, std::make_pair(i, c));
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const auto [i, child] = it->second;
    running.erase(it);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    finish_run(child, code, specs[i], dir, keys[i]);
    ++st.ran;
    if (code != 0) ++st.failed;
    if (!quiet) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cerr << fmt::format("[{}/{}] run {}{}  elapsed {}  ETA {}\n", st.ran, todo.size(), i,
                               code ? fmt::format(" failed ({})", code) : "", eta_text(el),
                               eta_text(el / st.ran * (todo.size() - st.ran)));
    }
  }
  return st;
}

}  // namespace edflow::sweep
