// Sweeps on a Slurm cluster: the runs not yet in the results folder become
// a job array (one task per chunk of runs), each task running the same
// per-run code as the local pool (runner.h) into the same folder, so
// `sweep collect` and resuming work the same way. The results folder and
// the edflow-vp binary must be on a filesystem every node sees.
#pragma once
#include <string>

#include "apps/sweep/sweep_file.h"

namespace edflow::sweep {

// Writes RESULTS/slurm/<stamp>/{tasks.json,job.sh} and runs sbatch (with
// --wait if asked). Returns sbatch's exit code; 0 with nothing to submit.
int submit_array(const Sweep& s, const SlurmOptions& o, bool wait);

// One array task: runs chunk `index` of the tasks file.
int run_task(const std::string& tasks_file, size_t index);

}  // namespace edflow::sweep
