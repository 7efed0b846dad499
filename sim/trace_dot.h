// --dot FILE: the PE/FIFO graph of a run in Graphviz DOT, from its report:
// a box per PE (its service II and utilisation), an edge per FIFO from its
// writer to its reader (its depth and measured occupancy: max and mean,
// red when it was ever full).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace edflow::sim {

std::string dot_graph(const nlohmann::json& report);
// Writes it to path.tmp and renames it; throws std::runtime_error on failure.
void write_dot(const std::string& path, const nlohmann::json& report);

}  // namespace edflow::sim
