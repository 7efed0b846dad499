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
#include <toml++/toml.h>

#ifndef EDFLOW_SOURCE_DIR
#define EDFLOW_SOURCE_DIR "."
#endif

namespace edflow::power {

namespace {

class Reader {
 public:
  Reader(const toml::table& t, std::string where) : t_(t), where_(std::move(where)) {}

  std::string text(const std::string& table, const std::string& key) {
    seen_.insert(table + "." + key);
    auto v = t_[table][key].value<std::string>();
    if (!v) fail(table + "." + key, "is missing or not a string");
    return *v;
  }
  double number(const std::string& table, const std::string& key) {
    const std::string entry = table + "." + key;
    seen_.insert(entry);
    auto node = t_[table][key];
    if (!node) fail(entry, "is missing");
    auto v = node.value<double>();
    if (!v || (!node.is_floating_point() && !node.is_integer())) fail(entry, "is not a number");
    if (*v < 0) fail(entry, "is negative (" + std::to_string(*v) + ")");
    return *v;
  }
  // Every key of the file must have been read.
  void reject_unknown() const {
    for (auto& [tk, tv] : t_) {
      const auto* sub = tv.as_table();
      if (!sub) fail(std::string(tk.str()), "is not a table of entries");
      for (auto& [k, v] : *sub) {
        const std::string entry = std::string(tk.str()) + "." + std::string(k.str());
        if (!seen_.count(entry)) fail(entry, "is not a known entry");
      }
    }
  }
  [[noreturn]] void fail(const std::string& entry, const std::string& why) const {
    throw std::invalid_argument("power profile " + where_ + ": " + entry + " " + why);
  }

 private:
  const toml::table& t_;
  std::string where_;
  std::set<std::string> seen_;
};

PerResource per_resource(Reader& r, const std::string& table) {
  return {r.number(table, "lut"), r.number(table, "ff"), r.number(table, "bram18k"),
          r.number(table, "dsp")};
}

}  // namespace

TechProfile parse_profile(const std::string& toml_text, const std::string& where) {
  toml::table t;
  try {
    t = toml::parse(toml_text, where);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << "power profile " << where << ": " << e.description() << " at line "
        << e.source().begin.line;
    throw std::invalid_argument(msg.str());
  }
  Reader r(t, where);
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
