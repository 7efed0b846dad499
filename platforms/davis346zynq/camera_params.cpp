#include "platforms/davis346zynq/camera_params.h"

#include <filesystem>
#include <stdexcept>

#include "reference/slice_geometry.h"

namespace edflow::davis {

namespace fs = std::filesystem;

static fs::path variants_dir() { return fs::path(EDFLOW_SOURCE_DIR) / "scenarios" / "variants"; }

std::string variant_file(const std::string& variant) {
  if (variant.find('/') != std::string::npos || variant.ends_with(".toml")) return variant;
  const fs::path p = variants_dir() / (variant + ".toml");
  std::error_code ec;
  if (fs::is_regular_file(p, ec)) return p.string();
  std::string names;
  for (auto& f : fs::directory_iterator(variants_dir(), ec))
    if (f.path().extension() == ".toml") names += (names.empty() ? "" : ", ") + f.path().stem().string();
  throw std::invalid_argument("--variant: '" + variant + "' is not a variant (" + names + ") in " +
                              variants_dir().string());
}

static void refuse_estimate_only(const ParamTree& tree) {
  for (auto& [name, e] : tree.entries())
    if (e.hardware == Hw::estimate_only && e.value() != e.default_value)
      throw std::invalid_argument(e.origin + ": parameter " + name + " = " + e.text() +
                                  " is a what-if of the resource estimate only (`edflow-vp resources "
                                  "--set " + name + "=...`); the simulated camera is built with " +
                                  e.default_value.dump());
}

// The simulated ABMOF has a spare slice (4) or none (3, cleared at the
// rotation by the background state machine); more are priced only.
static void check_simulated_slices(const PlatformConfig& cfg, const ParamTree& tree) {
  const auto& m = cfg.edflow.memory;
  const std::string origin = tree.entries().at("memory.slices").origin;
  if (m.slices > 4)
    throw std::invalid_argument(origin + ": parameter memory.slices = " + std::to_string(m.slices) +
                                " is a what-if of the resource estimate only (the simulated ABMOF has 3 "
                                "or 4 slices per scale)");
  if (m.slices == 3 && m.slice_clear != pe::SliceClearMode::Background)
    throw std::invalid_argument(origin + ": parameter memory.slices = 3 needs abmof.slice_clear=background "
                                "(as built the spare slice is cleared a few words per event: without a "
                                "spare there is nothing to clear meanwhile)");
}

void configure(PlatformConfig& cfg, ParamTree& tree, const ParamSources& src) {
  tree.bind(cfg);
  if (!src.variant.empty() && src.variant != "as-built")
    tree.load_toml(variant_file(src.variant), "variant " + src.variant);
  if (!src.config_file.empty()) tree.load_toml(src.config_file);
  // Re-building the IPs for another sensor: slice memories and address
  // widths follow from their sensor size (slice_geometry.h).
  if (!src.sensor.empty())
    for (auto& a : ref::sensor_assignments(src.sensor, "--sensor")) tree.set_assignment(a, "--sensor");
  for (auto& a : src.assignments) tree.set_assignment(a, "--set");
  cfg.validate();
  if (src.simulated) {
    refuse_estimate_only(tree);
    check_simulated_slices(cfg, tree);
  }
}

}  // namespace edflow::davis
