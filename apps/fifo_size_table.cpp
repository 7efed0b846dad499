#include "apps/fifo_size_table.h"

#include <algorithm>
#include <iostream>
#include <sstream>
#include <vector>

#include <fmt/format.h>

namespace edflow::app {

using nlohmann::json;

namespace {

std::string cell(const json& v) {
  return v.is_null() ? "-" : v.is_string() ? v.get<std::string>() : v.dump();
}
std::string csv_cell(const json& v) { return v.is_null() ? "" : cell(v); }

// Why depth advised - 1 fails, or why the FIFO was not searched.
std::string limit_cell(const json& f) {
  return f.contains("not_exercised") ? cell(f["not_exercised"]) : cell(f["limit_below_advised"]);
}

// A saving the resource model could not price, short for the table (the
// JSON has the model's message).
std::string saving_cell(const json& v) {
  return v.is_string() ? "outside the model's range" : cell(v);
}

}  // namespace

void print_table(const json& r) {
  std::vector<std::vector<std::string>> rows = {
      {"FIFO", "as built", "advised", "joint", "max occupancy (as built)", "BRAM18K saved", "at advised - 1"}};
  for (const auto& f : r["fifos"])
    rows.push_back({cell(f["name"]), cell(f["as_built"]), cell(f["advised"]), cell(f["joint"]),
                    cell(f["max_occupancy_as_built"]), saving_cell(f["bram18k_saved"]), limit_cell(f)});
  std::vector<size_t> w(rows[0].size(), 0);
  for (const auto& row : rows)
    for (size_t i = 0; i < row.size(); ++i) w[i] = std::max(w[i], row[i].size());
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) std::cout << (i ? "  " : "") << row[i] << std::string(w[i] - row[i].size(), ' ');
    std::cout << "\n";
  }
  for (const auto& f : r["fifos"])
    if (f.contains("non_monotone")) std::cout << "non-monotone " << cell(f["name"]) << ": " << cell(f["non_monotone"]) << "\n";
  const auto& m = r["method"];
  std::cout << fmt::format("probes: {} re-timed ({:.2f} s), {} full runs; {} fell back to full runs\n",
                           m["retimed_probes"].get<size_t>(), m["retime_wall_s"].get<double>(),
                           m["full_run_probes"].get<size_t>(), m["fell_back"].size());
  const auto& j = r["joint"];
  for (const auto& h : j["history"]) std::cout << "joint: " << h.get<std::string>() << "\n";
  std::cout << fmt::format("joint BRAM18K: {} as built, {} at the joint depths ({}); {}\n", cell(j["bram18k_as_built"]),
                           saving_cell(j["bram18k_joint"]),
                           j["bram18k_saved"].is_number() ? "saves " + cell(j["bram18k_saved"]) : cell(j["bram18k_saved"]),
                           cell(j["note"]));
}

std::string csv_of(const json& r) {
  std::ostringstream out;
  out << "fifo,as_built,advised,joint,max_occupancy_as_built,bram18k_saved,limit_below_advised\n";
  for (const auto& f : r["fifos"]) {
    // CSV quoting doubles each '"'. Copied char by char rather than by
    // insert(p, "\""): GCC 12 warns -Wrestrict (a false positive) on that insert.
    std::string limit;
    for (char c : limit_cell(f)) {
      limit += c;
      if (c == '"') limit += '"';
    }
    out << fmt::format("{},{},{},{},{},{},\"{}\"\n", cell(f["name"]), cell(f["as_built"]), csv_cell(f["advised"]),
                       csv_cell(f["joint"]), csv_cell(f["max_occupancy_as_built"]), csv_cell(f["bram18k_saved"]), limit);
  }
  return out.str();
}

}  // namespace edflow::app
