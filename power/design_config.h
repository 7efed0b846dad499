// The resource and power estimate as a function of the camera's parameter
// tree: design_from() reads every parameter that changes the priced
// hardware (each declared Hw::estimated or Hw::estimate_only where it
// lives); tests/power/param_walk_test.cpp checks that exactly those move the
// estimate.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "platforms/davis346zynq/camera_config.h"
#include "power/resources.h"

namespace edflow::power {

DesignConfig design_from(const davis::PlatformConfig& cfg);

// The tree a report's config section describes ({name: {value, ...}}, as
// ParamTree::effective writes it), each value set again by its name: how
// `run --power` prices the run it reports. Throws std::invalid_argument on
// an unknown name or a bad value.
// `sets` ("name=value", as --set) are applied after it, by the same parser.
davis::PlatformConfig platform_from_effective(const nlohmann::json& effective,
                                              const std::vector<std::string>& sets = {});

}  // namespace edflow::power
