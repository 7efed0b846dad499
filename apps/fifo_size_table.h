// The result of `edflow-vp fifo-size` (its JSON, apps/cmd_fifo_size.cpp)
// as the table it prints and as CSV.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace edflow::app {

// Every FIFO's row, the probes' method, the joint confirmation's history
// and BRAM18K, on stdout.
void print_table(const nlohmann::json& result);
// One line per FIFO; a figure that is null is an empty field.
std::string csv_of(const nlohmann::json& result);

}  // namespace edflow::app
