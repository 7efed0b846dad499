#include "power/activity.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

namespace edflow::power {

const char* action_name(Action a) {
  static constexpr std::array<const char*, kActions> names{
      "bram18k_read", "bram18k_write", "bram18k_clear", "sad_dsp",    "sad_lut",
      "add16",        "compare",       "fifo_push",     "fifo_pop",   "register_access",
      "axi_beat",     "usb_byte",      "usb_packet",    "aer_handshake"};
  return names.at(static_cast<size_t>(a));
}

void Activity::add(const std::string& module, Action a, double n) {
  auto& c = modules[module];
  c[static_cast<size_t>(a)] += n;
}

double Activity::count(const std::string& module, Action a) const {
  auto it = modules.find(module);
  return it == modules.end() ? 0.0 : it->second[static_cast<size_t>(a)];
}

double Activity::total(Action a) const {
  double n = 0;
  for (auto& [m, c] : modules) n += c[static_cast<size_t>(a)];
  return n;
}

Activity Activity::minus(const Activity& earlier) const {
  Activity d = *this;
  d.seconds -= earlier.seconds;
  d.events_in -= earlier.events_in;
  d.flow_vectors -= earlier.flow_vectors;
  for (auto& [m, c] : earlier.modules)
    for (size_t i = 0; i < kActions; ++i) d.modules[m][i] -= c[i];
  return d;
}

namespace {

bool has(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

// Tokens of a path split at '.' and '_'.
std::vector<std::string> tokens(const std::string& s) {
  std::vector<std::string> out(1);
  for (char ch : s) {
    if (ch == '.' || ch == '_') {
      if (!out.back().empty()) out.emplace_back();
    } else {
      out.back() += ch;
    }
  }
  if (out.back().empty()) out.pop_back();
  return out;
}

// A scale token: "s0", "scale1", "2".
bool is_scale(const std::string& t) {
  size_t i = t.rfind("scale", 0) == 0 ? 5 : (t.size() > 1 && t[0] == 's') ? 1 : 0;
  if (i >= t.size()) return false;
  for (; i < t.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(t[i]))) return false;
  return true;
}

// The platform's names (platforms/davis346zynq): PEs "top.edflow.abmof.s0.rw_slices",
// "top.edflow.sfast.rw_sae"; FIFOs "top.edflow.abmof.s0.columns",
// "top.edflow.sfast.pre_to_rw". A PE maps to "<ip>.<pe>" without its scale
// (abmof.rw_slices), every FIFO of an IP to "<ip>.streams".
std::string module_of(const std::string& path, bool fifo) {
  const auto t = tokens(path);
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] != "abmof" && t[i] != "sfast") continue;
    if (fifo) return t[i] + ".streams";
    std::string pe;
    for (size_t j = i + 1; j < t.size(); ++j)
      if (!is_scale(t[j])) pe += (pe.empty() ? "" : "_") + t[j];
    return pe.empty() ? t[i] : t[i] + "." + pe;
  }
  if (has(path, "usb")) return "usb";
  // The x/y/ts/pol FIFOs into the IPs (top.edflow.ip_input) are the AER
  // block's, as their BRAMs are (resources.cpp, aer_memories).
  if (has(path, "dvs") || has(path, "aer") || has(path, "multiplexer") || has(path, "sensor") ||
      has(path, "ip_input"))
    return "aer";
  return "platform";
}

// The scale a slice PE works on: its scale token (s0, scale1), else 0.
size_t scale_of(const std::string& path) {
  for (auto& t : tokens(path))
    if (is_scale(t)) return static_cast<size_t>(std::stoi(t.substr(t.find_first_of("0123456789"))));
  return 0;
}

double value(const nlohmann::json& group, const char* name) {
  auto it = group.find(name);
  if (it == group.end() || !it->is_object() || !it->contains("value")) return 0.0;
  return (*it)["value"].get<double>();
}

// One group's counters into the activity, by the names the models use; a
// FIFO is known by its "pushes" counter.
template <class Value>
void add_group(Activity& a, const std::string& path, bool fifo, const Value& value,
               const SliceAccessWidth& width) {
  if (has(path, "host")) return;  // the host PC is off chip
  if (path == "top.sensor") a.events_in += static_cast<uint64_t>(value("items_in"));
  const std::string m = module_of(path, fifo);
  a.add(m, Action::FifoPush, value("pushes"));
  a.add(m, Action::FifoPop, value("pops"));
  a.add(m, Action::RegisterAccess, value("reads") + value("writes"));
  a.add(m, Action::AxiBeat, value("beats"));
  a.add(m, Action::Compare, value("compares"));
  a.add(m, Action::Add16, value("adds"));
  const double computed = value("sad_ops_computed");
  const double sads = computed != 0 ? computed : value("sad_ops");
  a.add(m, Action::SadDsp, sads);
  a.add(m, Action::SadLut, sads);
  a.add(m, Action::AerHandshake, value("row_words") + value("col_words"));
  if (m == "usb") {
    a.add(m, Action::UsbByte, value("bytes"));
    a.add(m, Action::UsbPacket, value("packets"));
  }
  if (has(path, "rw_slices")) {  // ABMOF slice RAMs, per scale
    const double w = width.abmof_scale.at(std::min<size_t>(scale_of(path), 7));
    a.add(m, Action::BramRead, w * value("words_read"));
    a.add(m, Action::BramWrite, w * value("words_written"));
    a.add(m, Action::BramClear, w * value("words_cleared"));
  } else if (m.rfind("sfast", 0) == 0) {  // rwSAE: ring reads, read-modify-write, clear
    const double w = width.sfast;
    a.add(m, Action::BramRead, w * (value("ring_pixels_read") + value("words_written")));
    a.add(m, Action::BramWrite, w * value("words_written"));
    a.add(m, Action::BramClear, w * value("words_cleared"));
  }
  a.flow_vectors += static_cast<uint64_t>(value("valid_vectors"));
}

void drop_empty_rows(Activity& a) {
  for (auto it = a.modules.begin(); it != a.modules.end();) {
    bool any = false;
    for (double v : it->second) any = any || v != 0;
    it = any ? std::next(it) : a.modules.erase(it);
  }
}

}  // namespace

const std::set<std::string>& counters_read() {
  static const std::set<std::string> names{
      "items_in",   "pushes",          "pops",          "reads",         "writes",
      "beats",      "compares",        "adds",          "sad_ops",       "sad_ops_computed",
      "row_words",  "col_words",       "bytes",         "packets",       "words_read",
      "words_written", "words_cleared", "ring_pixels_read", "valid_vectors"};
  return names;
}

Activity activity_from_stats(const nlohmann::json& stats, double seconds,
                             const SliceAccessWidth& width) {
  Activity a;
  a.seconds = seconds;
  for (auto& [path, g] : stats.items())
    add_group(a, path, g.contains("pushes"), [&group = g](const char* n) { return value(group, n); }, width);
  drop_empty_rows(a);
  return a;
}

WindowedActivity::WindowedActivity(const sim::WindowedStats& stats, const SliceAccessWidth& width)
    : stats_(stats), width_(width) {
  for (auto& g : stats_.groups) {
    cursor_.emplace_back(g.counters.size(), 0);
    bool fifo = false;
    for (auto& c : g.counters) fifo = fifo || c.name == "pushes";
    fifo_.push_back(fifo);
  }
}

Activity WindowedActivity::next(double seconds, bool last) {
  Activity a;
  a.seconds = seconds;
  std::vector<double> counts;
  for (size_t gi = 0; gi < stats_.groups.size(); ++gi) {
    const auto& g = stats_.groups[gi];
    auto& cur = cursor_[gi];
    counts.assign(g.counters.size(), 0.0);
    bool any = false;
    for (size_t ci = 0; ci < g.counters.size(); ++ci) {
      const auto& b = g.counters[ci].buckets;
      for (; cur[ci] < b.size() && (last || b[cur[ci]].first <= window_); ++cur[ci])
        counts[ci] += static_cast<double>(b[cur[ci]].second);
      any = any || counts[ci] != 0;
    }
    if (!any) continue;
    const auto value = [&](const char* name) {
      for (size_t ci = 0; ci < g.counters.size(); ++ci)
        if (g.counters[ci].name == name) return counts[ci];
      return 0.0;
    };
    add_group(a, g.path, fifo_[gi], value, width_);
  }
  ++window_;
  drop_empty_rows(a);
  return a;
}

}  // namespace edflow::power
