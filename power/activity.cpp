#include "power/activity.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

namespace edflow::power {

const char* action_name(Action a) {
  static constexpr std::array<const char*, kActions> names{
      "bram18k_read", "bram18k_write", "bram18k_clear", "sad_dsp",    "sad_lut",
      "add16",        "compare",       "fifo_push",     "fifo_pop",   "register_access",
      "usb_byte",     "usb_packet",    "aer_handshake"};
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

// Where a declared use's counts go: one of the profile's actions, or one of
// the run's totals.
enum class Total { None, EventsIn, FlowVectors };
struct Target {
  Action action = Action::kCount;
  Total total = Total::None;
  double per_count = 1;  // primitives one counted access enables
};

[[noreturn]] void bad_declaration(const std::string& path, const std::string& what) {
  throw std::logic_error(path + ": its power declaration " + what + " (sim/power_decl.h, docs/power.md)");
}

double ram_width(const std::string& path, const sim::PowerDecl& d, const std::string& ram,
                 const SliceAccessWidth& width) {
  if (ram.empty()) return 1;
  if (ram == "sfast_slice") return width.sfast;
  if (ram == "abmof_slice") {
    if (d.scale < 0) bad_declaration(path, "reads ABMOF slice RAM but names no scale");
    return width.abmof_scale.at(std::min<size_t>(static_cast<size_t>(d.scale), width.abmof_scale.size() - 1));
  }
  bad_declaration(path, "names RAM '" + ram + "' the power model does not know");
}

Target target(const std::string& path, const sim::PowerDecl& d, const sim::PowerUse& u,
              const SliceAccessWidth& width) {
  if (!counters_read().count(u.counter))
    bad_declaration(path, "uses counter '" + u.counter + "', which power over time does not bucket (counters_read)");
  Target t;
  t.per_count = ram_width(path, d, u.ram, width);
  if (u.action == "events_in") t.total = Total::EventsIn;
  else if (u.action == "flow_vectors") t.total = Total::FlowVectors;
  else {
    for (size_t i = 0; i < kActions; ++i)
      if (u.action == action_name(static_cast<Action>(i))) t.action = static_cast<Action>(i);
    if (t.action == Action::kCount) bad_declaration(path, "names action '" + u.action + "' the profile does not have");
  }
  return t;
}

// Every counter of the group that could count a power action (every PE
// counts items_in: only a declaration makes it one) must be priced by the
// group's declaration, or the declaration says why it is not.
template <class Names>
void unattributed_in(const std::string& path, const sim::PowerDecl& d, const Names& counters,
                     std::vector<std::string>& out) {
  if (!d.not_priced.empty()) return;
  for (const std::string& c : counters) {
    if (c == "items_in" || !counters_read().count(c)) continue;
    bool used = false;
    for (const auto& u : d.uses) used = used || u.counter == c;
    if (!used) out.push_back(path + " (" + c + ")");
  }
}

// One group's counters into the activity, by its declaration.
template <class Value>
void add_group(Activity& a, const std::string& path, const sim::PowerDecl& d, const Value& value,
               const SliceAccessWidth& width) {
  if (!d.not_priced.empty()) return;
  for (const auto& u : d.uses) {
    const Target t = target(path, d, u, width);
    const double n = value(u.counter.c_str());
    if (t.total == Total::EventsIn) a.events_in += static_cast<uint64_t>(n);
    else if (t.total == Total::FlowVectors) a.flow_vectors += static_cast<uint64_t>(n);
    else a.add(d.module, t.action, t.per_count * n);
  }
}

const sim::PowerDecl& declaration(const PowerDeclarations& power, const std::string& path) {
  static const sim::PowerDecl none;
  auto it = power.find(path);
  return it == power.end() ? none : it->second;
}

std::vector<std::string> counter_names(const nlohmann::json& group) {
  std::vector<std::string> out;
  for (auto& [name, stat] : group.items())
    if (stat.is_object() && stat.contains("value")) out.push_back(name);
  return out;
}

void require_attributed(const std::vector<std::string>& missing) {
  if (missing.empty()) return;
  std::string list;
  for (auto& m : missing) list += (list.empty() ? "" : ", ") + m;
  throw std::logic_error("power: counters no power declaration prices: " + list +
                         " (the block must declare its power where it is built, sim/power_decl.h)");
}

double value(const nlohmann::json& group, const char* name) {
  auto it = group.find(name);
  if (it == group.end() || !it->is_object() || !it->contains("value")) return 0.0;
  return (*it)["value"].get<double>();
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
      "items_in",  "pushes",     "pops",          "reads",         "writes",           "beats",
      "compares",  "adds",       "sad_ops_computed", "row_words",  "col_words",        "bytes",
      "packets",   "words_read", "words_written", "words_cleared", "ring_pixels_read", "valid_vectors",
      "transfers", "decode_errors"};
  return names;
}

std::vector<std::string> unattributed(const nlohmann::json& stats, const PowerDeclarations& power) {
  std::vector<std::string> out;
  for (auto& [path, g] : stats.items()) unattributed_in(path, declaration(power, path), counter_names(g), out);
  return out;
}

Activity activity_from_stats(const nlohmann::json& stats, const PowerDeclarations& power, double seconds,
                             const SliceAccessWidth& width) {
  require_attributed(unattributed(stats, power));
  Activity a;
  a.seconds = seconds;
  for (auto& [path, g] : stats.items())
    add_group(a, path, declaration(power, path), [&group = g](const char* n) { return value(group, n); }, width);
  drop_empty_rows(a);
  return a;
}

WindowedActivity::WindowedActivity(const sim::WindowedStats& stats, const SliceAccessWidth& width)
    : stats_(stats), width_(width) {
  std::vector<std::string> missing;
  for (auto& g : stats_.groups) {
    cursor_.emplace_back(g.counters.size(), 0);
    std::vector<std::string> names;
    for (auto& c : g.counters) names.push_back(c.name);
    unattributed_in(g.path, g.power, names, missing);
  }
  require_attributed(missing);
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
    add_group(a, g.path, g.power, value, width_);
  }
  ++window_;
  drop_empty_rows(a);
  return a;
}

}  // namespace edflow::power
