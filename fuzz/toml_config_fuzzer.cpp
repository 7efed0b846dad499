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

// The value the configuration holds for a key of the file: a parameter,
// or one element of an array parameter ("match.npc[1]").
const nlohmann::json& bound(const nlohmann::json& eff, const std::string& key) {
  if (eff.contains(key)) return eff[key]["value"];
  const auto open = key.rfind('[');
  if (open != std::string::npos && key.back() == ']') {
    const std::string name = key.substr(0, open), index = key.substr(open + 1, key.size() - open - 2);
    if (eff.contains(name) && eff[name]["value"].is_array() && !index.empty() &&
        index.find_first_not_of("0123456789") == std::string::npos && index.size() < 4) {
      const size_t i = std::stoul(index);
      if (i < eff[name]["value"].size()) return eff[name]["value"][i];
    }
  }
  broken("'" + key + "' was accepted but names no parameter");
}

// One number of the file against the value it was bound to.
void check_number(const toml::node& v, const std::string& key, const nlohmann::json& got) {
  if (!got.is_number()) return;  // booleans and enums: by name
  if (auto i = v.as_integer()) {
    if (got.is_number_float() ? got.get<double>() != static_cast<double>(i->get())
                              : got.get<int64_t>() != i->get())
      broken(key + " = " + std::to_string(i->get()) + " in the file, " + got.dump() + " in the configuration");
  } else if (auto f = v.as_floating_point()) {
    const double want = f->get();
    if (!(got.get<double>() == want)) broken(key + " = " + std::to_string(want) + " in the file, " + got.dump());
  }
}

// Each number in the file (by dotted name, an array element by element)
// against the bound value.
void check_numbers(const toml::table& t, const std::string& prefix, const nlohmann::json& eff) {
  for (auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (auto sub = v.as_table()) {
      check_numbers(*sub, key, eff);
      continue;
    }
    const nlohmann::json& got = bound(eff, key);
    if (auto a = v.as_array()) {
      if (!got.is_array() || got.size() != a->size())
        broken(key + ": an array of " + std::to_string(a->size()) + " in the file, " + got.dump() + " bound");
      for (size_t i = 0; i < a->size(); ++i) check_number(*a->get(i), key + "[" + std::to_string(i) + "]", got[i]);
      continue;
    }
    check_number(v, key, got);
  }
}

void check_ranges(const nlohmann::json& eff) {
  for (auto& [name, e] : eff.items()) {
    const auto& v = e["value"];
    // An array's range is each element's.
    for (const auto& x : v.is_array() ? v : nlohmann::json::array({v})) {
      if (!x.is_number()) continue;  // booleans, enums and strings: by name
      const double d = x.get<double>();  // NaN fails both comparisons
      if (!(d >= e["range"][0].get<double>() && d <= e["range"][1].get<double>()))
        broken(name + " = " + x.dump() + " is outside its range " + e["range"].dump());
    }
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
