#include "power/profile.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/strict_toml.h"

#ifndef EDFLOW_SOURCE_DIR
#define EDFLOW_SOURCE_DIR "."
#endif

namespace edflow::power {

namespace {

// The profile's entries, table.key, through the one strict reader: every
// entry must be there with its type, and no other may be.
class Reader {
 public:
  explicit Reader(const TomlFile& f) : f_(f) {}

  std::string text(const std::string& table, const std::string& key) {
    const toml::node& n = entry(table, key);
    if (!n.is_string()) fail(&n, table + "." + key, "is not a string");
    return n.as_string()->get();
  }
  double number(const std::string& table, const std::string& key) {
    const std::string name = table + "." + key;
    const toml::node& n = entry(table, key);
    if (!n.is_floating_point() && !n.is_integer()) fail(&n, name, "is not a number");
    const double v = *n.value<double>();
    if (v < 0) fail(&n, name, "is negative (" + std::to_string(v) + ")");
    return v;
  }
  // Every key of the file must have been read.
  void reject_unknown() const {
    for (auto& [tk, tv] : f_.root) {
      const auto* sub = tv.as_table();
      if (!sub) fail(&tv, std::string(tk.str()), "is not a table of entries");
      for (auto& [k, v] : *sub) {
        const std::string name = std::string(tk.str()) + "." + std::string(k.str());
        if (!seen_.count(name)) fail(&v, name, "is not a known entry");
      }
    }
  }

 private:
  const toml::node& entry(const std::string& table, const std::string& key) {
    seen_.insert(table + "." + key);
    const toml::table* t = f_.root[table].as_table();
    const toml::node* n = t ? t->get(key) : nullptr;
    if (!n) fail(nullptr, table + "." + key, "is missing");
    return *n;
  }
  [[noreturn]] void fail(const toml::node* at, const std::string& name, const std::string& why) const {
    throw std::invalid_argument("power profile " + (at ? f_.where(*at) : f_.path) + ": " + name + " " + why);
  }

  const TomlFile& f_;
  std::set<std::string> seen_;
};

PerResource per_resource(Reader& r, const std::string& table) {
  return {r.number(table, "lut"), r.number(table, "ff"), r.number(table, "bram18k"),
          r.number(table, "dsp")};
}

}  // namespace

TechProfile parse_profile(const std::string& toml_text, const std::string& where) {
  TomlFile file;
  try {
    file = TomlFile::parse_text(toml_text, where);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("power profile ") + e.what());
  }
  Reader r(file);
  TechProfile p;
  p.name = r.text("profile", "name");
  p.technology = r.text("profile", "technology");
  for (size_t i = 0; i < kActions; ++i)
    p.energy_pj[i] = r.number("energy_pj", action_name(static_cast<Action>(i)));
  p.idle_uw_per_mhz = per_resource(r, "idle_uw_per_mhz");
  p.static_uw = per_resource(r, "static_uw");
  p.device_static_w = r.number("static_uw", "device_w");
  p.ps7_w = r.number("fixed_dynamic_w", "ps7");
  p.clocking_w = r.number("fixed_dynamic_w", "clocking");
  p.other_pl_w = r.number("fixed_dynamic_w", "other_pl");
  p.device = per_resource(r, "device");
  auto& c = p.calibration;
  c.activity = r.number("calibration", "activity");
  c.idle = r.number("calibration", "idle");
  c.fixed = r.number("calibration", "fixed");
  c.lut_abmof = r.number("calibration", "lut_abmof");
  c.ff_abmof = r.number("calibration", "ff_abmof");
  c.lut_sfast = r.number("calibration", "lut_sfast");
  c.ff_sfast = r.number("calibration", "ff_sfast");
  r.reject_unknown();
  return p;
}

TechProfile load_profile(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument("power profile " + path + ": cannot open the file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_profile(ss.str(), path);
}

std::string profile_path(const std::string& name_or_path) {
  if (std::filesystem::exists(name_or_path)) return name_or_path;
  return std::string(EDFLOW_SOURCE_DIR) + "/power/profiles/" + name_or_path + ".toml";
}

nlohmann::json TechProfile::to_json() const {
  nlohmann::json j;
  j["name"] = name;
  j["technology"] = technology;
  for (size_t i = 0; i < kActions; ++i) j["energy_pj"][action_name(static_cast<Action>(i))] = energy_pj[i];
  j["device"] = {{"lut", device.lut}, {"ff", device.ff}, {"bram18k", device.bram18k}, {"dsp", device.dsp}};
  j["calibration"] = {{"activity", calibration.activity}, {"idle", calibration.idle},
                      {"fixed", calibration.fixed},       {"lut_abmof", calibration.lut_abmof},
                      {"ff_abmof", calibration.ff_abmof}, {"lut_sfast", calibration.lut_sfast},
                      {"ff_sfast", calibration.ff_sfast}};
  return j;
}

}  // namespace edflow::power
