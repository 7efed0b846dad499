// What each PE can really do, in the run report: its service II (the
// cycles its own cost formula gives per item, what it would sustain as the
// bottleneck) as a histogram and by kind of item, beside the achieved
// interval (its "ii_cycles": mostly the input's spacing); the latency to
// a streamed result's last column; and the PE that bounds the pipeline on
// this input (the most work: the highest total service time) with its
// utilisation.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "sim/pe.h"
#include "sim/time.h"

namespace edflow::sim {

// Service figures of one PE over a run of `span` simulated time. A PE that
// keeps them by kind (the EDFLOW stages: a KindHistogram "service_cycles",
// models/pe/item_service.h) gives its histograms; any other PE's II is its
// own cost (nothing else adds to its busy time), so its mean is busy time
// per item.
nlohmann::json service_json(const Pe& pe, Tick span);
// Adds "service_cycles" (and "latency_stream_end_cycles") to every PE of
// report["pes"] and the "bottleneck" section.
void add_service_sections(nlohmann::json& report, Tick span);
// The terminal line naming the bounding PE (empty if there is none).
std::string bottleneck_line(const nlohmann::json& report);

}  // namespace edflow::sim
