// The search behind `edflow-vp fifo-size`: for each FIFO whose depth is a
// parameter, the least depth at which a recording loses nothing more and
// keeps its throughput and p99 latency, found by full runs (child
// `edflow-vp run`s, or re-timed: fifo_retimed_probes.h) in a bisection
// over [min, as built].
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace edflow::app {

// A FIFO depth parameter and, if the platform has one, the level parameter
// that must stay below it (the throttle of the same FIFO), scaled with it.
struct FifoParam {
  std::string name;
  int as_built = 0, min = 1;
  std::string level;  // e.g. edflow.fifo.ip_throttle for edflow.fifo.ip_input
  int level_as_built = 0;
  std::vector<std::string> sets(int depth) const;  // "--set" values for this depth
};

// The depth parameters of `edflow-vp params --json`, found by name (so the
// list follows renames): a leaf naming a FIFO or in a ".fifo" group, an
// integer, not a level, margin or width.
std::vector<FifoParam> fifo_params(const nlohmann::json& params);

// The figures a probe is judged on, per recording.
struct Figures {
  bool ran = false;               // exit 0, status completed
  std::string error;              // why not
  std::map<std::string, uint64_t> losses;  // "place: reason" -> count
  double throughput = 0;          // host events per simulated second
  double p99_us = 0;
  std::map<std::string, std::pair<int, double>> fifos;  // report FIFO -> depth, max occupancy
  double wall_s = 0;
};
Figures figures_of(const nlohmann::json& report, int exit_code, const std::string& error);

// Why the as-built runs (their reports) do not exercise the FIFO of `p`,
// "" when they do. A FIFO that is not in the run has nothing to lose at any
// depth, so probing it would advise its range minimum for nothing.
std::string not_exercised(const FifoParam& p, const std::vector<nlohmann::json>& reports);

struct Tolerance {
  double latency_pct = 0, throughput_pct = 0;
};

// "" when `probe` is as good as `base`, else what it lost (the first reason).
std::string verdict(const Figures& probe, const Figures& base, const Tolerance& tol);

// One FIFO's search state: every depth probed and its verdict.
struct Search {
  FifoParam param;
  std::map<int, std::string> probed;  // depth -> verdict ("" passed)
  std::set<std::string> report_fifos;  // the report's FIFOs whose depth it set
  bool non_monotone = false;
  std::string non_monotone_note;
  std::string not_exercised;  // why the runs do not exercise it (not_exercised()): not searched

  int lo() const;  // the highest failing depth (min - 1 if none)
  int hi() const;  // the least passing depth above lo() (as built passes)
  bool done() const { return hi() == lo() + 1; }
  std::vector<int> next(size_t k) const;  // up to k depths to probe next
  void record(int depth, const std::string& v);
};

}  // namespace edflow::app
