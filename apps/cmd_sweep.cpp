// edflow-vp sweep: architecture exploration.
//   edflow-vp sweep SWEEP.toml [-j N]           runs what the results folder lacks, writes the CSV
//   edflow-vp sweep SWEEP.toml --slurm [...]    submits what it lacks as a Slurm job array
//   edflow-vp sweep collect SWEEP.toml          the CSV and Pareto front from the results folder
//   edflow-vp sweep --vary NAME=V1,V2 ... --input REC   a quick grid in one table (vary_table.h)
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/command.h"
#include "apps/sweep/runner.h"
#include "apps/sweep/sweep_file.h"
#include "apps/sweep/sweep_slurm.h"
#include "apps/sweep/sweep_table.h"
#include "apps/sweep/vary_table.h"
#include "common/output_file.h"

namespace {

namespace fs = std::filesystem;
namespace sw = edflow::sweep;

struct Options {
  sw::VaryOptions vary;
  std::string file, shared, csv, results;
  int jobs = 0;
  bool quiet = false;
  bool slurm = false, wait = false;
  std::string partition, mem, time;
  int chunk = 0, cpus = 0;
  std::string task_file;
  size_t task_index = 0;
};

// The CSV and the Pareto front of what the results folder holds; 1 if a run failed or is missing.
int table(const sw::Sweep& s, const Options& o) {
  auto rows = sw::collect_rows(s);
  sw::mark_pareto(rows, s.pareto);
  const std::string csv = o.csv.empty() ? s.csv : o.csv;
  edflow::output::write_file(csv, sw::csv_text(s, rows));
  sw::print_summary(s, rows);
  std::cout << "CSV: " << csv << "\n";
  return std::all_of(rows.begin(), rows.end(), [](const sw::Row& r) { return r.status == "completed"; }) ? 0 : 1;
}

sw::Sweep load(const Options& o) {
  sw::Sweep s = sw::load_sweep(o.file, o.shared);
  if (!o.results.empty()) {
    if (o.csv.empty() && s.csv == (s.results / "sweep.csv").string()) s.csv = (fs::path(o.results) / "sweep.csv").string();
    s.results = o.results;
  }
  return s;
}

int run_file(const Options& o) {
  const sw::Sweep s = load(o);
  fs::create_directories(s.results);
  if (o.slurm) {
    sw::SlurmOptions so = s.slurm;
    if (!o.partition.empty()) so.partition = o.partition;
    if (!o.mem.empty()) so.mem = o.mem;
    if (!o.time.empty()) so.time = o.time;
    if (o.chunk > 0) so.chunk = o.chunk;
    if (o.cpus > 0) so.cpus_per_task = o.cpus;
    const int rc = sw::submit_array(s, so, o.wait);
    return rc != 0 || !o.wait ? rc : table(s, o);
  }
  const size_t cores = static_cast<size_t>(std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN)));
  const size_t jobs = o.jobs > 0 ? static_cast<size_t>(o.jobs) : s.jobs > 0 ? s.jobs : cores;
  // The first run alone: a figure name no run has stops the sweep now, not after it.
  const bool first_alone = !s.runs.empty() && !sw::have_result(s.results, s.keys[0]);
  if (first_alone) {
    const auto first = sw::run_one(sw::self_path(), s.runs[0], s.results, s.keys[0]);
    if (first.value("exit_code", 1) == 0) sw::check_figure_names(s, sw::flatten(first["report"]));
  }
  const auto st = sw::run_pool(sw::self_path(), s.runs, s.keys, s.results, jobs, o.quiet);
  std::cout << "sweep: ran " << st.ran + first_alone << ", reused " << st.reused - first_alone << "\n";
  return table(s, o);
}

void legacy_options(CLI::App& sub, const std::shared_ptr<Options>& o) {
  sw::VaryOptions& v = o->vary;
  sub.add_option("--vary", v.vary, "NAME=V1,V2,...: a parameter and its values (repeat: every combination)");
  sub.add_flag("--power", v.power, "with --vary: estimate resources and power for every configuration");
  sub.add_option("--json", v.json_out, "with --vary: write every configuration's figures as JSON");
  sub.add_option("--keep-reports", v.keep, "with --vary: keep each run's JSON report and log in this folder");
  auto pass = [o](const std::string& flag) {
    return [o, flag](const std::string& val) { o->vary.run_args.insert(o->vary.run_args.end(), {flag, val}); };
  };
  sub.add_option_function<std::string>("--input", pass("--input"), "with --vary: event file every run replays");
  sub.add_option_function<std::string>("--generate", pass("--generate"), "with --vary: a generated stream");
  sub.add_option_function<std::vector<std::string>>(
      "--set", [o](const std::vector<std::string>& sets) { for (const auto& a : sets) o->vary.run_args.insert(o->vary.run_args.end(), {"--set", a}); },
      "with --vary: NAME=VALUE for every run");
  sub.add_option_function<std::string>("--config", pass("--config"), "with --vary: TOML configuration for every run");
  sub.add_option_function<std::string>("--variant", pass("--variant"), "with --vary: as-built or thesis");
  sub.add_option_function<std::string>("--sensor", pass("--sensor"), "with --vary: WxH the IPs are built for");
}

void slurm_options(CLI::App& sub, Options& o) {
  sub.add_flag("--slurm", o.slurm, "submit the missing runs as a Slurm job array instead of running them here");
  sub.add_option("--partition", o.partition, "Slurm partition (default: the sweep file's [slurm] or the cluster's)");
  sub.add_option("--chunk", o.chunk, "runs per array task (default 1)");
  sub.add_option("--cpus-per-task", o.cpus, "CPUs per task (default 1)");
  sub.add_option("--mem", o.mem, "memory per task, as sbatch takes it (default 2G)");
  sub.add_option("--time", o.time, "time limit per task, as sbatch takes it (default 01:00:00)");
  sub.add_flag("--wait", o.wait, "wait for the array to finish, then write the CSV");
}

edflow::app::CommandSetup setup = [](CLI::App& sub) -> std::function<int()> {
  auto o = std::make_shared<Options>();
  sub.add_option("file", o->file, "sweep file (docs/sweeps.md); without it, --vary")->check(CLI::ExistingFile);
  sub.add_option("--shared-dir", o->shared, "folder recordings are relative to (default: $EDFLOW_SHARED_DIR or a 'shared' folder above)");
  sub.add_option("-j,--jobs", o->jobs, "runs at a time (default: the sweep file's, else the cores)");
  sub.add_option("--csv", o->csv, "write the CSV here instead of the sweep file's");
  sub.add_option("--results", o->results, "results folder instead of the sweep file's");
  sub.add_flag("--quiet,-q", o->quiet, "no progress lines");
  legacy_options(sub, o);
  slurm_options(sub, *o);
  CLI::App* collect = sub.add_subcommand("collect", "write the CSV and Pareto front from the results folder");
  collect->add_option("file", o->file, "sweep file")->required()->check(CLI::ExistingFile);
  collect->add_option("--shared-dir", o->shared, "as for the sweep");
  collect->add_option("--csv", o->csv, "write the CSV here instead of the sweep file's");
  collect->add_option("--results", o->results, "results folder instead of the sweep file's");
  CLI::App* task = sub.add_subcommand("task", "(run by a Slurm array task) run one chunk of a tasks file");
  task->group("");
  task->add_option("tasks", o->task_file, "tasks.json")->required();
  task->add_option("--index", o->task_index, "the array task id")->required();
  return [o, collect, task]() -> int {
    if (task->parsed()) return sw::run_task(o->task_file, o->task_index);
    if (collect->parsed()) return table(load(*o), *o);
    if (!o->file.empty()) {
      if (!o->vary.vary.empty()) throw std::invalid_argument("give a sweep file or --vary, not both");
      return run_file(*o);
    }
    if (o->vary.vary.empty()) throw std::invalid_argument("give a sweep file (SWEEP.toml) or at least one --vary NAME=V1,V2,...");
    o->vary.jobs = o->jobs;
    o->vary.csv = o->csv;
    o->vary.quiet = o->quiet;
    return sw::vary_sweep(o->vary);
  };
};

const edflow::app::RegisterCommand reg{"sweep", "explore configurations: sweep files (resumable, Slurm) or --vary grids", setup};

}  // namespace
