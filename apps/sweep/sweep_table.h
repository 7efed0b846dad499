// A sweep's results as one tidy table: a row per run (its axis values, its
// status, its figures) read back from the results folder, the Pareto front
// over the chosen objectives, the CSV and the terminal summary.
#pragma once
#include <string>
#include <vector>

#include "apps/sweep/figures.h"
#include "apps/sweep/sweep_file.h"

namespace edflow::sweep {

struct Row {
  size_t index = 0;
  std::string key, status;  // status: completed, failed (exit N), missing
  Figures figures;
  bool pareto = false;
};

// Throws naming the sweep file if a CSV or Pareto figure is not among `f`.
void check_figure_names(const Sweep& s, const Figures& f);

// Every run of the sweep as found in its results folder (missing ones say so).
std::vector<Row> collect_rows(const Sweep& s);

// Marks the rows no other completed row dominates (at least as good in
// every objective, better in one).
void mark_pareto(std::vector<Row>& rows, const std::vector<Objective>& objectives);

std::string csv_text(const Sweep& s, const std::vector<Row>& rows);

// The Pareto front (or the first rows without objectives) on the terminal.
void print_summary(const Sweep& s, const std::vector<Row>& rows);

}  // namespace edflow::sweep
