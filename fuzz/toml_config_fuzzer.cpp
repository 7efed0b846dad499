// The TOML configuration (`run -c FILE`, common/param_tree.h) under
// libFuzzer, over the camera's whole parameter tree as `run` binds it.
// Promises: a std::invalid_argument naming the key, or a configuration in
// which every number the file gives is the value the parameter took (no
// cast, no wrap) and every parameter lies in its range (no NaN).
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <toml++/toml.h>

#include "fuzz/fuzz_input.h"
#include "platforms/davis346zynq/camera_params.h"

namespace {

using edflow::fuzz::broken;

// Each number in the file (by dotted name) against the bound value.
void check_numbers(const toml::table& t, const std::string& prefix, const nlohmann::json& eff) {
  for (auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (auto sub = v.as_table()) {
      check_numbers(*sub, key, eff);
      continue;
    }
    if (!eff.contains(key)) broken("'" + key + "' was accepted but names no parameter");
    const auto& got = eff[key]["value"];
    if (!got.is_number()) continue;  // booleans and enums: by name
    if (auto i = v.as_integer()) {
      if (got.is_number_float() ? got.get<double>() != static_cast<double>(i->get())
                                : got.get<int64_t>() != i->get())
        broken(key + " = " + std::to_string(i->get()) + " in the file, " + got.dump() + " in the configuration");
    } else if (auto f = v.as_floating_point()) {
      const double want = f->get();
      if (!(got.get<double>() == want)) broken(key + " = " + std::to_string(want) + " in the file, " + got.dump());
    }
  }
}

void check_ranges(const nlohmann::json& eff) {
  for (auto& [name, e] : eff.items()) {
    const auto& v = e["value"];
    if (!v.is_number()) continue;  // booleans and enums: by name
    const double x = v.get<double>();  // NaN fails both comparisons
    if (!(x >= e["range"][0].get<double>() && x <= e["range"][1].get<double>()))
      broken(name + " = " + std::to_string(x) + " is outside its range " + e["range"].dump());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = edflow::fuzz::write_input(data, size, ".toml");
  edflow::davis::PlatformConfig cfg;
  edflow::ParamTree tree;
  try {
    edflow::davis::configure(cfg, tree, {"as-built", path, "", {}});
  } catch (const std::invalid_argument&) {
    return 0;  // the clean refusal, naming the key and line
  }
  const nlohmann::json eff = tree.effective();
  check_ranges(eff);
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error&) {
    broken("the binder accepted a file toml++ cannot parse");
  }
  check_numbers(root, "", eff);
  return 0;
}
