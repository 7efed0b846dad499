// A scenario (scenarios/*.toml): one configured run of the virtual camera
// and the bounds its figures must keep. docs/scenarios.md shows the format.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "apps/sweep/figures.h"
#include "apps/sweep/runner.h"

namespace edflow::sweep {

struct Expectation {
  std::string figure;  // a name of figures.h
  std::string op;      // eq, le, lt, ge, gt, approx
  double value = 0;
  double tolerance = 0;  // approx: |x - value| <= tolerance
  std::string where;     // file:line
  bool holds(double x) const;
  std::string text() const;  // "le 35"
};

struct Scenario {
  std::string path, name, description;
  RunSpec spec;
  std::vector<Expectation> expect;
};

struct ScenarioOptions {
  bool full = false;       // ignore [ci]: the whole input
  std::string shared;      // --shared-dir
  std::filesystem::path work;  // where actions and scenes are written
};

Scenario load_scenario(const std::string& path, const ScenarioOptions& o);

// Every expectation that fails on these figures, one message each ("" if all hold);
// an unknown figure name throws (figures.h names the closest).
std::vector<std::string> check(const Scenario& s, const Figures& f);

}  // namespace edflow::sweep
