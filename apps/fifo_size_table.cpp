#include "apps/fifo_size_table.h"

#include <algorithm>
#include <iostream>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace edflow::app {

using nlohmann::json;

namespace {

std::string cell(const json& v) {
  return v.is_null() ? "-" : v.is_string() ? v.get<std::string>() : v.dump();
}
// A CSV field (RFC 4180): quoted, each '"' doubled, when it holds a
// separator, a quote or a line break (a message of the resource model
// holds commas), or always. Copied char by char rather than by
// insert(p, "\""): GCC 12 warns -Wrestrict (a false positive) on that insert.
std::string csv_field(const std::string& s, bool always_quoted = false) {
  if (!always_quoted && s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    q += c;
    if (c == '"') q += '"';
  }
  return q + '"';
}
std::string csv_cell(const json& v) { return v.is_null() ? "" : csv_field(cell(v)); }

// Why depth advised - 1 fails, or why the FIFO was not searched.
std::string limit_cell(const json& f) {
  return f.contains("not_exercised") ? cell(f["not_exercised"]) : cell(f["limit_below_advised"]);
}

// A saving the resource model could not price, short for the table (the
// JSON has the model's message).
std::string saving_cell(const json& v) {
  return v.is_string() ? "outside the model's range" : cell(v);
}

// LUT and FF of the model are fitted (not whole): whole numbers in the
// table, two decimals in the CSV, exact in the JSON.
std::string luts(const json& v, const char* format) {
  return v.is_number() ? fmt::format(fmt::runtime(format), v.get<double>()) : "";
}

// "BRAM18K / LUT / FF" saved, of a row or of the joint result.
std::string savings_cell(const json& f) {
  if (f["bram18k_saved"].is_null()) return "-";
  if (f["bram18k_saved"].is_string()) return saving_cell(f["bram18k_saved"]);
  return fmt::format("{} / {} / {}", cell(f["bram18k_saved"]), luts(f["lut_saved"], "{:.0f}"),
                     luts(f["ff_saved"], "{:.0f}"));
}

// The six saving fields, the total's then the USB FIFO row's, comma-separated.
std::string csv_savings(const json& f) {
  std::vector<std::string> cells;
  for (const json* part : {&f, &f["usb_fifo"]}) {
    cells.push_back(csv_cell((*part)["bram18k_saved"]));
    for (const char* k : {"lut_saved", "ff_saved"}) {
      const json& v = (*part)[k];
      cells.push_back(v.is_number() ? luts(v, "{:.2f}") : csv_cell(v));
    }
  }
  return fmt::format("{}", fmt::join(cells, ","));
}

}  // namespace

void print_table(const json& r) {
  std::vector<std::vector<std::string>> rows = {
      {"FIFO", "as built", "advised", "joint", "max occupancy (as built)", "BRAM18K / LUT / FF saved",
       "usb.fifo BRAM18K saved", "at advised - 1"}};
  for (const auto& f : r["fifos"])
    rows.push_back({cell(f["name"]), cell(f["as_built"]), cell(f["advised"]), cell(f["joint"]),
                    cell(f["max_occupancy_as_built"]), savings_cell(f), saving_cell(f["usb_fifo"]["bram18k_saved"]),
                    limit_cell(f)});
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
  if (j["bram18k_saved"].is_number())
    std::cout << fmt::format("joint saves BRAM18K / LUT / FF: {} of Table 6.5's total; {} in the USB FIFO's row "
                             "usb.fifo (outside that total)\n",
                             savings_cell(j), savings_cell(j["usb_fifo"]));
}

std::string csv_of(const json& r) {
  std::ostringstream out;
  out << "fifo,as_built,advised,joint,max_occupancy_as_built,bram18k_saved,lut_saved,ff_saved,"
         "usb_fifo_bram18k_saved,usb_fifo_lut_saved,usb_fifo_ff_saved,limit_below_advised\n";
  for (const auto& f : r["fifos"]) {
    out << fmt::format("{},{},{},{},{},{},{}\n", csv_cell(f["name"]), csv_cell(f["as_built"]), csv_cell(f["advised"]),
                       csv_cell(f["joint"]), csv_cell(f["max_occupancy_as_built"]), csv_savings(f),
                       csv_field(limit_cell(f), true));
  }
  return out.str();
}

}  // namespace edflow::app
