#include "sim/trace_dot.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace edflow::sim {

using nlohmann::json;

static std::string q(const std::string& s) { return json(s).dump(); }

std::string dot_graph(const json& r) {
  std::string out = "digraph edflow {\n  rankdir=LR;\n  node [shape=box, fontname=\"monospace\", fontsize=10];\n"
                    "  edge [fontname=\"monospace\", fontsize=9];\n";
  std::set<std::string> nodes;
  for (auto& [name, pe] : r["pes"].items()) {
    nodes.insert(name);
    std::string label = name;
    if (pe.contains("service_cycles"))
      label += fmt::format("\\nservice {:.1f} cyc, util {:.1f}%", pe["service_cycles"]["mean"].get<double>(),
                           100 * pe["service_cycles"]["utilisation"].get<double>());
    const bool bound = r.contains("bottleneck") && r["bottleneck"]["pe"] == name;
    out += fmt::format("  {} [label={}{}];\n", q(name), q(label), bound ? ", style=bold, color=red" : "");
  }
  for (auto& [path, f] : r["fifos"].items()) {
    for (const char* end : {"writer", "reader"}) {
      const std::string n = f[end].get<std::string>();
      if (nodes.insert(n).second) out += fmt::format("  {} [shape=ellipse];\n", q(n));
    }
    const auto& occ = f["occupancy"];
    const bool full = f.contains("first_full") && !f["first_full"].is_null();
    out += fmt::format("  {} -> {} [label={}{}];\n", q(f["writer"].get<std::string>()),
                       q(f["reader"].get<std::string>()),
                       q(fmt::format("{}\\ndepth {}, max {}, mean {:.2f}", path, f["depth"].get<size_t>(),
                                     occ["max"].get<size_t>(), occ["mean"].get<double>())),
                       full ? ", color=red" : "");
  }
  return out + "}\n";
}

void write_dot(const std::string& path, const json& report) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!(f << dot_graph(report)) || !f.flush()) throw std::runtime_error("--dot: cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace edflow::sim
