#include "apps/fifo_size_saving.h"

#include <stdexcept>

#include "power/design_config.h"
#include "power/profile.h"
#include "power/resources.h"

namespace edflow::app {

using nlohmann::json;

namespace {

json figures(const power::Resources& r) { return {{"bram18k", r.bram18k}, {"lut", r.lut}, {"ff", r.ff}}; }

json difference(const json& a, const json& b) {
  return {{"bram18k", a["bram18k"].get<int64_t>() - b["bram18k"].get<int64_t>()},
          {"lut", a["lut"].get<double>() - b["lut"].get<double>()},
          {"ff", a["ff"].get<double>() - b["ff"].get<double>()}};
}

}  // namespace

json priced(const json& config, const std::vector<std::string>& sets) {
  try {
    const power::DesignConfig cfg = power::design_from(power::platform_from_effective(config, sets));
    const auto profile = power::load_profile(power::profile_path("xc7z100-1"));
    const power::ResourceTable t = power::estimate_resources(cfg, profile.calibration);
    return {{"total", figures(t.total())}, {"usb_fifo", figures(t.at("usb.fifo"))}};
  } catch (const std::exception& e) {
    return std::string("the resource model rejects it: ") + e.what();
  }
}

json saved(const json& as_built, const json& with) {
  if (as_built.is_string()) return as_built;
  if (with.is_string()) return with;
  return {{"total", difference(as_built["total"], with["total"])},
          {"usb_fifo", difference(as_built["usb_fifo"], with["usb_fifo"])}};
}

void add_savings(json& row, const json& saving, bool modelled) {
  auto part = [&](const char* p, const char* fig) {
    return !modelled ? json(nullptr) : saving.is_string() ? saving : saving[p][fig];
  };
  row["bram18k_saved"] = part("total", "bram18k");
  row["lut_saved"] = part("total", "lut");
  row["ff_saved"] = part("total", "ff");
  row["usb_fifo"] = {{"bram18k_saved", part("usb_fifo", "bram18k")},
                     {"lut_saved", part("usb_fifo", "lut")},
                     {"ff_saved", part("usb_fifo", "ff")}};
}

}  // namespace edflow::app
