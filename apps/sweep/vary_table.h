// edflow-vp sweep --vary NAME=V1,V2 ...: every combination of the lists, run
// in a temporary folder and compared in one table against the first (the
// baseline). Sweep files (sweep_file.h) add resuming, samples and Pareto.
#pragma once
#include <string>
#include <vector>

namespace edflow::sweep {

struct VaryOptions {
  std::vector<std::string> vary;      // name=v1,v2,...
  std::vector<std::string> run_args;  // given to every run (--input, --set ...)
  bool power = false;
  int jobs = 0;
  std::string csv, json_out, keep;
  bool quiet = false;
};

int vary_sweep(const VaryOptions& o);

}  // namespace edflow::sweep
