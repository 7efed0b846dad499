// A sweep file (SWEEP.toml): the runs of an architecture exploration —
// grids, ranges and seeded random or Latin-hypercube samples over
// parameters, several inputs, and the input options as axes — plus where
// the results go, the CSV's figures and the Pareto objectives.
// docs/sweeps.md shows the format.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "apps/sweep/runner.h"

namespace edflow::sweep {

struct Objective {
  std::string figure;
  bool maximise = false;
};

struct SlurmOptions {
  std::string partition, mem = "2G", time = "01:00:00";
  int cpus_per_task = 1;
  int chunk = 1;  // runs per array task
};

struct Sweep {
  std::string path, name;
  std::filesystem::path results;  // one KEY.json per run
  std::string csv;                // the tidy table
  size_t jobs = 0;                // 0: the cores
  std::vector<std::string> axis_names;  // the CSV's parameter columns, in order
  std::vector<std::string> figures;     // the CSV's figure columns
  std::vector<Objective> pareto;
  SlurmOptions slurm;
  std::vector<RunSpec> runs;
  std::vector<std::string> keys;  // run_key of each run
};

// `shared` is --shared-dir (recordings are relative to the shared folder).
Sweep load_sweep(const std::string& path, const std::string& shared);

}  // namespace edflow::sweep
