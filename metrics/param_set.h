// Setting and listing the reference library's parameters by name
// ("feedback.closed_loop=true"), so the accuracy command exposes every
// parameter of Table 6.2 without a hand-kept option per parameter, and the
// effective configuration goes into every JSON report (STYLE.md 7).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "metrics/efast.h"
#include "reference/abmof_as_built.h"
#include "reference/sfast_as_built.h"

namespace edflow::metrics {

struct PipelineConfig {
  ref::AbmofConfig abmof;
  ref::SfastConfig sfast;
  EfastConfig efast;
};

// "as-built" (the camera as the HLS sources build it) or "thesis" (the
// variant of §6.3-6.4: both SFAST rings, 32x32-pixel areas, exposure in
// [1 ms, 100 ms], feedback closed in hardware towards d_targ, 10 % density
// checks). Throws std::invalid_argument for another name.
PipelineConfig pipeline_config(const std::string& variant);

// Applies "name=value" to the parameter of that name (abmof's, then
// sfast's: rotation.* goes to both, since the two IPs rotate alike).
// Throws std::invalid_argument naming the parameter on an unknown name or a
// bad value; values outside a parameter's range throw from Param itself.
void set_parameter(PipelineConfig& cfg, const std::string& assignment);

// Every parameter: {"abmof": {name: {value, default, description}}, "sfast": ...}.
nlohmann::json describe(const PipelineConfig& cfg);

}  // namespace edflow::metrics
