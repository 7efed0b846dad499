#include "apps/sweep/sweep_table.h"

#include <iostream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace edflow::sweep {
namespace {

std::string csv_field(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string out = "\"";
  for (char c : v) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

bool dominates(const Row& a, const Row& b, const std::vector<Objective>& obj) {
  bool better = false;
  for (const auto& o : obj) {
    const double x = a.figures.at(o.figure), y = b.figures.at(o.figure);
    if (o.maximise ? x < y : x > y) return false;
    better = better || x != y;
  }
  return better;
}

std::string figure_cell(const Row& r, const std::string& name) {
  const auto it = r.figures.find(name);
  return it == r.figures.end() ? "" : fmt::format("{}", it->second);
}

}  // namespace

void check_figure_names(const Sweep& s, const Figures& f) {
  for (const auto& name : s.figures) {
    try {
      (void)figure(f, name);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(s.path + ": " + e.what());
    }
  }
}

std::vector<Row> collect_rows(const Sweep& s) {
  std::vector<Row> rows;
  bool checked = false;
  for (size_t i = 0; i < s.runs.size(); ++i) {
    Row r{i, s.keys[i], "missing", {}, false};
    if (have_result(s.results, s.keys[i])) {
      const auto res = read_result(s.results, s.keys[i]);
      const int code = res.value("exit_code", -1);
      r.status = code == 0 ? "completed" : fmt::format("failed (exit {})", code);
      if (res.contains("report") && res["report"].is_object()) r.figures = flatten(res["report"]);
      if (code == 0 && !checked) {  // a column name the runs do not have is a typo: say so once
        check_figure_names(s, r.figures);
        checked = true;
      }
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

void mark_pareto(std::vector<Row>& rows, const std::vector<Objective>& objectives) {
  if (objectives.empty()) return;
  auto usable = [&](const Row& r) {
    if (r.status != "completed") return false;
    for (const auto& o : objectives)
      if (!r.figures.count(o.figure)) return false;
    return true;
  };
  for (auto& r : rows) {
    if (!usable(r)) continue;
    r.pareto = true;
    for (const auto& other : rows)
      if (&other != &r && usable(other) && dominates(other, r, objectives)) {
        r.pareto = false;
        break;
      }
  }
}

std::string csv_text(const Sweep& s, const std::vector<Row>& rows) {
  std::ostringstream out;
  out << "run,key";
  for (const auto& a : s.axis_names) out << "," << csv_field(a);
  out << ",status";
  for (const auto& f : s.figures) out << "," << csv_field(f);
  if (!s.pareto.empty()) out << ",pareto";
  out << "\n";
  for (const Row& r : rows) {
    out << r.index << "," << r.key.substr(0, 16);
    for (const auto& [name, value] : s.runs[r.index].columns) out << "," << csv_field(value);
    out << "," << csv_field(r.status);
    for (const auto& f : s.figures) out << "," << figure_cell(r, f);
    if (!s.pareto.empty()) out << "," << (r.status == "completed" ? (r.pareto ? "1" : "0") : "");
    out << "\n";
  }
  return out.str();
}

void print_summary(const Sweep& s, const std::vector<Row>& rows) {
  size_t done = 0, failed = 0, missing = 0, front = 0;
  for (const auto& r : rows) {
    done += r.status == "completed";
    missing += r.status == "missing";
    failed += r.status != "completed" && r.status != "missing";
    front += r.pareto;
  }
  std::cout << fmt::format("{}: {} runs, {} completed, {} failed, {} missing\n", s.name, rows.size(), done, failed,
                           missing);
  if (s.pareto.empty()) return;
  std::string objectives;
  for (const auto& o : s.pareto) objectives += fmt::format("{}{} ({})", objectives.empty() ? "" : ", ", o.figure, o.maximise ? "max" : "min");
  std::cout << fmt::format("Pareto front over {}: {} runs\n", objectives, front);
  for (const auto& r : rows) {
    if (!r.pareto) continue;
    std::string line = fmt::format("  run {}:", r.index);
    for (const auto& [name, value] : s.runs[r.index].columns) line += fmt::format(" {}={}", name, value);
    line += "  ->";
    for (const auto& o : s.pareto) line += fmt::format(" {}={}", o.figure, figure_cell(r, o.figure));
    std::cout << line << "\n";
  }
}

}  // namespace edflow::sweep
