#include "sim/trace_vcd.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "sim/pe.h"

namespace edflow::sim {

namespace {

// VCD identifier codes: base 94 over the printable characters '!'..'~'.
std::string code(size_t i) {
  std::string s;
  do {
    s += static_cast<char>('!' + i % 94);
    i /= 94;
  } while (i);
  return s;
}

std::string bits(uint64_t v, unsigned width) {
  std::string s;
  for (unsigned b = width; b-- > 0;) s += (v >> b & 1) ? '1' : '0';
  return s;
}

// Scopes as a tree, written as nested $scope blocks.
struct Scope {
  std::map<std::string, Scope> children;
  std::vector<size_t> vars;
};

}  // namespace

VcdTrace::VcdTrace(const TraceOptions& o) : o_(o) {
  std::FILE* f = std::fopen((o_.vcd + ".tmp").c_str(), "w");  // fail now, not after the run
  if (!f) throw std::runtime_error("--vcd: cannot write " + o_.vcd + ".tmp");
  std::fclose(f);
}

VcdTrace::~VcdTrace() {
  try {
    finish(kNever);
  } catch (...) {
  }
}

int VcdTrace::signal(const std::string& scope, const char* leaf, unsigned width) {
  const std::string full = scope + "." + leaf;
  if (auto it = by_name_.find(full); it != by_name_.end()) return it->second;
  bool selected = o_.signals.empty();
  for (auto& p : o_.signals) selected = selected || name_matches(p, full);
  const int id = selected ? static_cast<int>(signals_.size()) : kExcluded;
  if (selected) {
    signals_.push_back({scope, leaf, std::max(1u, width)});
    signals_.back().known = std::string_view(leaf) != "value";  // a register's reset value is not reported
  }
  by_name_.emplace(full, id);
  return id;
}

void VcdTrace::change(int s, Tick t, uint64_t v) {
  if (s == kExcluded || done_ || t >= o_.to) return;
  Signal& sig = signals_[static_cast<size_t>(s)];
  if (sig.recorded && sig.last == v) return;  // a register written again with its value
  sig.recorded = true;
  sig.last = v;
  if (t < o_.from) {
    sig.initial = v;
    sig.known = true;
    return;
  }
  if (changes_.size() >= o_.max_records) {
    truncated_ = true;
    return;
  }
  changes_.push_back({t, static_cast<uint32_t>(s), v});
}

void VcdTrace::item(const Pe& pe, Tick start, Tick busy_end, Tick stall, const char*, uint64_t) {
  auto it = by_object_.find(&pe);
  if (it == by_object_.end()) it = by_object_.emplace(&pe, signal(pe.name(), "state", 2)).first;
  change(it->second, start, 1);
  if (stall) change(it->second, busy_end, 2);
  change(it->second, busy_end + stall, 0);
}

void VcdTrace::level(const FifoBase& f, Tick t, size_t level) {
  auto it = by_object_.find(&f);
  if (it == by_object_.end())
    it = by_object_.emplace(&f, signal(f.path(), "level", static_cast<unsigned>(std::bit_width(f.depth())))).first;
  change(it->second, t, level);
}

void VcdTrace::instant(std::string_view place, const char* what, Tick t, uint64_t) {
  const int s = signal(std::string(place), what, 32);
  if (s == kExcluded) return;
  change(s, t, ++signals_[static_cast<size_t>(s)].count);
}

void VcdTrace::value(std::string_view name, Tick t, uint64_t v) {
  change(signal(std::string(name), "value", 64), t, v);
}

void VcdTrace::finish(Tick end) {
  if (done_) return;
  done_ = true;
  write(end);
}

void VcdTrace::write(Tick end) {
  std::stable_sort(changes_.begin(), changes_.end(), [](const Change& a, const Change& b) { return a.t < b.t; });
  Scope root;
  for (size_t i = 0; i < signals_.size(); ++i) {
    Scope* s = &root;
    const std::string& path = signals_[i].scope;
    for (size_t a = 0; a <= path.size();) {
      const size_t b = std::min(path.find('.', a), path.size());
      s = &s->children[path.substr(a, b - a)];
      a = b + 1;
    }
    s->vars.push_back(i);
  }
  const std::string tmp = o_.vcd + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error("--vcd: cannot write " + tmp);
  std::string out = "$version edflow-vp $end\n$timescale 1ps $end\n";
  if (truncated_) out += fmt::format("$comment truncated at {} changes $end\n", o_.max_records);
  const auto scopes = [&](auto& self, const std::string& name, const Scope& s) -> void {
    out += "$scope module " + name + " $end\n";
    for (size_t i : s.vars)
      out += fmt::format("$var wire {} {} {} $end\n", signals_[i].width, code(i), signals_[i].leaf);
    for (auto& [child, c] : s.children) self(self, child, c);
    out += "$upscope $end\n";
  };
  for (auto& [name, s] : root.children) scopes(scopes, name, s);
  out += "$enddefinitions $end\n";
  out += fmt::format("#{}\n$dumpvars\n", o_.from);
  for (size_t i = 0; i < signals_.size(); ++i)
    out += signals_[i].known ? fmt::format("b{} {}\n", bits(signals_[i].initial, signals_[i].width), code(i))
                             : fmt::format("bx {}\n", code(i));
  out += "$end\n";
  Tick at = o_.from;
  for (size_t k = 0; k < changes_.size(); ++k) {
    const Change& c = changes_[k];
    // Of several changes of one signal at one time the last counts.
    bool later = false;
    for (size_t m = k + 1; m < changes_.size() && changes_[m].t == c.t && !later; ++m)
      later = changes_[m].signal == c.signal;
    if (later) continue;
    if (c.t != at) out += fmt::format("#{}\n", at = c.t);
    out += fmt::format("b{} {}\n", bits(c.v, signals_[c.signal].width), code(c.signal));
    if (out.size() > (1 << 20)) {
      std::fputs(out.c_str(), f);
      out.clear();
    }
  }
  if (end != kNever && end > at && end < o_.to) out += fmt::format("#{}\n", end);
  std::fputs(out.c_str(), f);
  const bool ok = !std::ferror(f);
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("--vcd: error while writing " + tmp);
  std::filesystem::rename(tmp, o_.vcd);
}

}  // namespace edflow::sim
