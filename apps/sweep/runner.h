// One run of a sweep or scenario: a child `edflow-vp run` (SystemC
// elaborates once per process) whose report lands in a results folder under
// the run's key, written atomically, so a killed sweep loses only the runs
// in flight and a repeated one reuses the rest. The local pool and the Slurm
// tasks both go through run_one / start + finish here.
#pragma once
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace edflow::sweep {

namespace fs = std::filesystem;

struct RunSpec {
  // Arguments of `edflow-vp run` as (flag, value) pairs; value empty for a bare flag.
  std::vector<std::pair<std::string, std::string>> args;
  // What the CSV shows of this run: axis name and value, in axis order.
  std::vector<std::pair<std::string, std::string>> columns;
};

// SHA-256 of the canonical configuration (the argument pairs sorted, each
// file argument replaced by its content's SHA-256) and the tool version.
std::string run_key(const RunSpec& spec, const std::string& tool_version);

fs::path result_path(const fs::path& dir, const std::string& key);
bool have_result(const fs::path& dir, const std::string& key);

struct Child {
  pid_t pid = -1;
  fs::path report, log;
};
Child start_run(const std::string& self, const RunSpec& spec, const fs::path& dir, const std::string& key);
// Wraps the child's report with its key, configuration and exit code into
// the result file (atomically) and returns that result.
nlohmann::json finish_run(const Child& c, int exit_code, const RunSpec& spec, const fs::path& dir,
                          const std::string& key);
// Start, wait, finish: a Slurm task's way.
nlohmann::json run_one(const std::string& self, const RunSpec& spec, const fs::path& dir, const std::string& key);

nlohmann::json read_result(const fs::path& dir, const std::string& key);

struct PoolStats {
  size_t reused = 0, ran = 0, failed = 0;
};
// Every spec without a result in `dir`, `jobs` at a time, with progress and
// an ETA on stderr unless quiet.
PoolStats run_pool(const std::string& self, const std::vector<RunSpec>& specs,
                   const std::vector<std::string>& keys, const fs::path& dir, size_t jobs, bool quiet);

std::string self_path();
std::string sha256_text(const std::string& text);

}  // namespace edflow::sweep
