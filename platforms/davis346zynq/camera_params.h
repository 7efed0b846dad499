// Filling the camera's parameter tree (camera_config.h) the one way every
// command does: bind it, then apply in order the variant file, the -c TOML
// file, --sensor and each --set; then check the rules across parameters.
// Each value remembers where it was set (the report's config section).
#pragma once
#include <string>
#include <vector>

#include "common/param_tree.h"
#include "platforms/davis346zynq/camera_config.h"

namespace edflow::davis {

struct ParamSources {
  std::string variant = "as-built";      // a file of scenarios/variants/ by name, or a path
  // The {}: a designated initializer that leaves them out ({.variant = ...})
  // is then free of GCC's -Wmissing-field-initializers.
  std::string config_file{};               // TOML, optional
  std::string sensor{};                    // "WxH": the sensor the IPs are built for
  std::vector<std::string> assignments{};  // --set name=value
  // A command that simulates the camera (run, golden, accuracy) refuses a
  // what-if of the estimate alone (Hw::estimate_only) away from its default;
  // `resources` prices it.
  bool simulated = true;
};

// scenarios/variants/NAME.toml for a bare name; a path as it is. Throws
// std::invalid_argument listing the variants for a name without a file.
std::string variant_file(const std::string& variant);

// Throws std::invalid_argument naming the parameter and where it was set.
void configure(PlatformConfig& cfg, ParamTree& tree, const ParamSources& src);

}  // namespace edflow::davis
