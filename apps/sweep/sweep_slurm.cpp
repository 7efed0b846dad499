#include "apps/sweep/sweep_slurm.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "common/output_file.h"

namespace edflow::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string job_script(const fs::path& dir, size_t tasks, const SlurmOptions& o) {
  std::string s = "#!/bin/sh\n# edflow-vp sweep --slurm: one array task per chunk of runs (tasks.json)\n";
  s += "#SBATCH --job-name=edflow-sweep\n";
  s += fmt::format("#SBATCH --array=0-{}\n", tasks - 1);
  s += fmt::format("#SBATCH --cpus-per-task={}\n#SBATCH --mem={}\n#SBATCH --time={}\n", o.cpus_per_task, o.mem, o.time);
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  s += "#SBATCH --output=" + (dir / "task_%a.log").string() + "\n";
  s += fmt::format("exec {} sweep task {} --index \"$SLURM_ARRAY_TASK_ID\"\n", quote(self_path()),
                   quote((dir / "tasks.json").string()));
  return s;
}

}  // namespace

int submit_array(const Sweep& s, const SlurmOptions& o, bool wait) {
  if (o.chunk < 1) throw std::invalid_argument("--chunk must be at least 1");
  json chunks = json::array();
  std::vector<std::string> seen;
  for (size_t i = 0; i < s.runs.size(); ++i) {
    if (have_result(s.results, s.keys[i]) || std::find(seen.begin(), seen.end(), s.keys[i]) != seen.end()) continue;
    seen.push_back(s.keys[i]);
    if (chunks.empty() || chunks.back().size() >= static_cast<size_t>(o.chunk)) chunks.push_back(json::array());
    chunks.back().push_back({{"key", s.keys[i]}, {"args", s.runs[i].args}, {"columns", s.runs[i].columns}});
  }
  std::cout << fmt::format("sweep: {} runs, {} already in {}, {} to submit in {} array tasks\n", s.runs.size(),
                           s.runs.size() - seen.size(), s.results.string(), seen.size(), chunks.size());
  if (chunks.empty()) return 0;
  const auto stamp = std::chrono::system_clock::now().time_since_epoch() / std::chrono::milliseconds(1);
  const fs::path dir = fs::absolute(s.results / "slurm" / fmt::format("{}-{}", stamp, ::getpid()));
  fs::create_directories(dir);
  output::write_file((dir / "tasks.json").string(),
                     json({{"results", fs::absolute(s.results).string()}, {"chunks", chunks}}).dump(1) + "\n", false);
  output::write_file((dir / "job.sh").string(), job_script(dir, chunks.size(), o), false);
  const std::string cmd = std::string("sbatch --parsable") + (wait ? " --wait " : " ") + quote((dir / "job.sh").string());
  std::cout << "sweep: " << cmd << std::endl;
  const int st = std::system(cmd.c_str());
  const int code = WIFEXITED(st) ? WEXITSTATUS(st) : 1;
  if (code != 0) std::cerr << "edflow-vp: error: sbatch exited with " << code << " (job in " << dir.string() << ")\n";
  return code;
}

int run_task(const std::string& tasks_file, size_t index) {
  std::ifstream in(tasks_file);
  const json t = in ? json::parse(in, nullptr, false) : json();
  if (t.is_discarded() || !t.contains("chunks")) throw std::invalid_argument(tasks_file + ": not a tasks file");
  if (index >= t["chunks"].size())
    throw std::invalid_argument(fmt::format("{}: task {} of {}", tasks_file, index, t["chunks"].size()));
  const fs::path results = t["results"].get<std::string>();
  int failed = 0;
  for (const auto& run : t["chunks"][index]) {
    RunSpec spec{run["args"].get<decltype(RunSpec::args)>(), run["columns"].get<decltype(RunSpec::columns)>()};
    const std::string key = run["key"];
    if (have_result(results, key)) continue;  // a requeued task keeps what is done
    const auto r = run_one(self_path(), spec, results, key);
    failed += r.value("exit_code", 1) != 0;
    std::cout << fmt::format("run {}: exit {}\n", key.substr(0, 16), r.value("exit_code", -1));
  }
  return failed ? 1 : 0;
}

}  // namespace edflow::sweep
