// The trace options of `edflow-vp run` (--timeline, --vcd, --dot and their
// window), registered in one place.
#pragma once
#include <CLI/CLI.hpp>

#include "sim/trace_window.h"

namespace edflow::app {

void add_trace_options(CLI::App& sub, sim::TraceOptions& t);

}  // namespace edflow::app
