#include "apps/sweep/figures.h"

#include <algorithm>
#include <cctype>
#include <numeric>
#include <stdexcept>

#include "platforms/davis346zynq/pe_roles.h"

namespace edflow::sweep {
namespace {

using nlohmann::json;

// The member, or an empty value: reports of failed runs lack sections.
const json& sub(const json& j, const char* key) {
  static const json none = json::object();
  return j.is_object() && j.contains(key) ? j[key] : none;
}

// The SystemC root's prefix, by the platform's name for it.
std::string strip_top(const std::string& name) {
  static const std::string root = std::string(davis::pe_role::kTop) + ".";
  return name.rfind(root, 0) == 0 ? name.substr(root.size()) : name;
}

// A reason like "usb_fifo_full (words)" as one name part: "usb_fifo_full_words".
std::string name_part(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
    if (keep) out += c;
    else if (!out.empty() && out.back() != '_') out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

void put_numbers(Figures& f, const std::string& prefix, const json& obj) {
  for (const auto& [k, v] : obj.items())
    if (v.is_number()) f[prefix + k] = v.get<double>();
}

void add_fifos(Figures& f, const json& fifos) {
  for (const auto& [name, fifo] : fifos.items()) {
    const std::string p = "fifo." + strip_top(name) + ".";
    const json& occ = sub(fifo, "occupancy");
    f[p + "max"] = occ.value("max", 0.0);
    f[p + "mean"] = occ.value("mean", 0.0);
    f[p + "full_us"] = occ.value("time_full_us", 0.0);
    f[p + "depth"] = fifo.value("depth", 0.0);
    f[p + "pushes"] = fifo.value("pushes", 0.0);
    f[p + "rejected"] = fifo.value("rejected", 0.0);
    f[p + "writer_blocked_us"] = fifo.value("writer_blocked_time", 0.0) / 1e6;  // ps
  }
}

void add_pes(Figures& f, const json& pes) {
  for (const auto& [name, pe] : pes.items()) {
    const std::string p = "pe." + strip_top(name) + ".";
    for (const char* k : {"items_in", "items_out", "busy_share", "starved_share", "backpressure_share"})
      if (pe.contains(k) && pe[k].is_number()) f[p + k] = pe[k].get<double>();
    if (pe.contains("ii_cycles")) put_numbers(f, p + "ii.", pe["ii_cycles"]);
    if (pe.contains("latency_cycles")) put_numbers(f, p + "latency.", pe["latency_cycles"]);
  }
}

// Drops lose events; skips (flow not computed, the event still counted) do not.
void add_drops(Figures& f, const json& drops) {
  double lost = 0, skipped = 0;
  for (const auto& d : drops) {
    const double n = d.value("count", 0.0);
    const std::string reason = d.value("reason", std::string());
    f["drops." + strip_top(d.value("place", std::string())) + "." + name_part(reason)] += n;
    (reason.find("skipped") != std::string::npos ? skipped : lost) += n;
  }
  f["drops.total"] = lost;
  f["skips.total"] = skipped;
}

// register_write.<register>.<n>.<time>: a configuration write's issued,
// accepted and first-used times (us), its value and the event that first
// used it, and the two steps between (the bus; the wait for the PE's next
// item); a write never used has no first-use figures.
void add_register_writes(Figures& f, const json& writes) {
  for (const auto& w : writes) {
    const std::string p =
        "register_write." + w.value("register", std::string("?")) + "." + std::to_string(w.value("write", 0)) + ".";
    for (const char* k : {"value", "issued_us", "accepted_us", "first_used_us", "event"})
      if (w.contains(k) && w[k].is_number()) f[p + k] = w[k].get<double>();
    if (f.count(p + "issued_us") && f.count(p + "accepted_us"))
      f[p + "issued_to_accepted_us"] = f[p + "accepted_us"] - f[p + "issued_us"];
    if (f.count(p + "accepted_us") && f.count(p + "first_used_us"))
      f[p + "accepted_to_used_us"] = f[p + "first_used_us"] - f[p + "accepted_us"];
  }
}

void add_output(Figures& f, const json& r) {
  const json& out = sub(r, "output");
  const json& host = sub(out, "host");
  f["output.host_events"] = host.value("events", 0.0);
  const json& latency = sub(host, "latency_us");
  for (const auto& [k, v] : latency.items())
    if (v.is_number()) f["latency." + k + "_us"] = v.get<double>();
  const json& registers = sub(out, "registers");
  for (const auto& [ip, regs] : registers.items())
    put_numbers(f, "registers." + ip + ".", regs);
  put_numbers(f, "replay.", sub(out, "replay"));
  add_register_writes(f, sub(out, "register_writes"));
  f["output.corners"] = f.count("registers.sfast.corners") ? f["registers.sfast.corners"] : 0;
  const json& stats = sub(r, "stats");
  const std::string feedback = edflow::davis::pe_role::flow_output();
  double vectors = 0;
  if (stats.contains(feedback) && stats[feedback].contains("valid_vectors"))
    vectors = stats[feedback]["valid_vectors"].value("value", 0.0);
  f["output.flow_vectors"] = vectors;
}

void add_power(Figures& f, const json& power) {
  const json& p = sub(power, "power");
  f["power.edflow_dynamic_w"] = p.value("edflow_dynamic_w", 0.0);
  f["power.static_w"] = p.value("static_w", 0.0);
  f["power.fixed_w"] = p.value("fixed_w", 0.0);
  f["power.total_w"] = p.value("total_dynamic_w", 0.0) + p.value("static_w", 0.0);
  const json& t = sub(power, "resources_total");
  f["resources.bram18k"] = t.value("bram18k", 0.0);
  f["resources.dsp48"] = t.value("dsp", 0.0);
  f["resources.lut"] = t.value("lut", 0.0);
  f["resources.ff"] = t.value("ff", 0.0);
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

Figures flatten(const json& r) {
  Figures f;
  const json& run = sub(r, "run");
  f["run.events_in"] = run.value("events_in", 0.0);
  f["run.simulated_time_s"] = run.value("simulated_time_s", 0.0);
  add_fifos(f, sub(r, "fifos"));
  add_pes(f, sub(r, "pes"));
  add_drops(f, sub(r, "drops"));
  add_output(f, r);
  const json& findings = sub(r, "findings");
  for (const auto& x : findings)
    f["findings." + x.value("code", std::string("?"))] += x.value("occurrences", 1.0);
  if (r.contains("power")) add_power(f, r["power"]);
  return f;
}

std::vector<std::string> closest(const Figures& f, const std::string& name, size_t n) {
  std::vector<std::pair<size_t, std::string>> d;
  for (const auto& [k, v] : f) d.emplace_back(edit_distance(k, name), k);
  std::sort(d.begin(), d.end());
  std::vector<std::string> out;
  for (size_t i = 0; i < d.size() && i < n; ++i) out.push_back(d[i].second);
  return out;
}

double figure(const Figures& f, const std::string& name) {
  const auto it = f.find(name);
  if (it != f.end()) return it->second;
  // A finding the run did not make occurred 0 times (codes: docs/scenarios.md).
  if (name.rfind("findings.", 0) == 0 && name.size() > 9) return 0;
  std::string near;
  for (const auto& c : closest(f, name)) near += (near.empty() ? "" : ", ") + c;
  std::string hint = name.rfind("power.", 0) == 0 || name.rfind("resources.", 0) == 0
                         ? " (power and resources need power = true)" : "";
  throw std::invalid_argument("no figure '" + name + "'" + hint + "; closest: " + near);
}

}  // namespace edflow::sweep
