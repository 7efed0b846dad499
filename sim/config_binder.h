// Binds every Param of a configuration to its name, so it can be set from a
// TOML file or `--set name=value` on the command line, strictly: an unknown
// key or an impossible value is an error naming it (STYLE.md 7). The
// effective configuration, with descriptions, goes into every report.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "common/param.h"

namespace edflow::sim {

class ConfigBinder {
 public:
  // cfg.visit(f) calls f(param) for each of its Params (as the reference
  // configurations do); the binder keeps references to them.
  template <class Cfg>
  void bind(Cfg& cfg) {
    cfg.visit([this](const auto& p) { add(const_cast<std::remove_cvref_t<decltype(p)>&>(p)); });
  }

  template <class T>
  void add(Param<T>& p) {
    Entry e;
    e.description = p.description();
    e.set = [&p](const std::string& text) { p = parse<T>(p.name(), text); };
    e.value = [&p] { return to_json_value(p.get()); };
    e.default_value = to_json_value(p.default_value());
    e.range = {to_json_value(p.lo()), to_json_value(p.hi())};
    // One name may stand for several copies of a parameter (both IPs'
    // rotation logic): setting it sets all of them.
    auto [it, fresh] = entries_.emplace(p.name(), std::move(e));
    if (!fresh) {
      auto first = std::move(it->second.set);
      it->second.set = [first = std::move(first), &p](const std::string& text) {
        first(text);
        p = parse<T>(p.name(), text);
      };
    }
  }

  bool has(const std::string& name) const { return entries_.count(name) != 0; }
  // "name=value"; throws std::invalid_argument naming the key.
  void set_assignment(const std::string& assignment);
  void set(const std::string& name, const std::string& value, const std::string& where = "");
  // A TOML file whose (dotted or nested) keys are parameter names.
  void load_toml(const std::string& path);
  nlohmann::json effective() const;

 private:
  struct Entry {
    std::string description;
    std::function<void(const std::string&)> set;
    std::function<nlohmann::json()> value;
    nlohmann::json default_value;
    nlohmann::json range;
  };

  template <class T>
  static nlohmann::json to_json_value(T v) {
    if constexpr (std::is_enum_v<T>) return enum_name(v);
    else return v;
  }

  template <class T>
  static T parse(const char* name, const std::string& text) {
    if constexpr (std::is_same_v<T, bool>) {
      if (text == "true" || text == "1" || text == "on") return true;
      if (text == "false" || text == "0" || text == "off") return false;
      throw std::invalid_argument(std::string("parameter ") + name + ": '" + text +
                                  "' is not a boolean (true/false)");
    } else if constexpr (std::is_enum_v<T>) {
      return parse_enum<T>(name, text);
    } else if constexpr (std::is_integral_v<T>) {
      return static_cast<T>(parse_integer(name, text));
    } else {
      return static_cast<T>(parse_real(name, text));
    }
  }
  static long long parse_integer(const char* name, const std::string& text);
  static double parse_real(const char* name, const std::string& text);

  std::map<std::string, Entry> entries_;
};

}  // namespace edflow::sim
