// The parameter registry of one run (gem5's config tree, SCC's CCI broker):
// every Param of the configuration, bound by its name, so it can be set
// from a TOML file, a variant file or `--set name=value` with one parser
// (common/param_text.h), strictly: an unknown key or an impossible value is
// an error naming it and where it came from (STYLE.md 7). Each entry knows
// its type, unit, range, hardware effect and where its value was set; the
// effective tree goes into every report and prints back as TOML.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/param_array.h"
#include "common/param_text.h"

namespace edflow {

class ParamTree {
 public:
  struct Entry {
    std::string type;  // "int", "int64", "real", "bool", "enum" or "string" (of each element of an array)
    size_t length = 0;  // elements of a ParamArray, 0 for a scalar
    std::string description;
    Unit unit = Unit::none;
    Hw hardware = Hw::no;
    std::vector<std::string> choices;  // enum names; for bool "true", "false"
    std::string origin = "default";    // default, --set, --sensor, FILE:LINE, variant NAME (FILE:LINE)
    std::function<void(const std::string&)> set;  // an array's whole text "3,1,1"
    std::function<void(size_t, const std::string&)> set_element;  // arrays only
    std::function<nlohmann::json()> value;
    std::function<std::string()> text;  // the value as the parser reads it back
    nlohmann::json default_value;
    nlohmann::json range;
  };

  // cfg.visit(f) calls f(param) for each of its Params; the tree keeps
  // references to them. A name bound twice is a declaration error (one
  // parameter, one place).
  template <class Cfg>
  void bind(Cfg& cfg) {
    cfg.visit([this](const auto& p) { add(const_cast<std::remove_cvref_t<decltype(p)>&>(p)); });
  }

  template <class T>
  void add(Param<T>& p) {
    Entry e;
    e.type = type_name<T>();
    e.description = p.description();
    e.unit = p.unit();
    e.hardware = p.hardware();
    if constexpr (std::is_enum_v<T>)
      for (auto* n : EnumNames<T>::names) e.choices.emplace_back(n);
    e.set = [&p](const std::string& t) { p = parse_param_text<T>(p.name(), t, p.lo(), p.hi()); };
    e.value = [&p] { return to_json_value(p.get()); };
    e.text = [&p] { return to_text(p.get()); };
    e.default_value = to_json_value(p.default_value());
    e.range = {to_json_value(p.lo()), to_json_value(p.hi())};
    if (!entries_.emplace(p.name(), std::move(e)).second)
      throw std::logic_error(std::string("parameter ") + p.name() + " is declared twice");
  }

  // One value per element, the --set text "3,1,1" (exactly size() of them),
  // or one element as `name[i]=v`. The elements' former names are refused
  // naming the element that replaced them.
  template <class T, size_t N>
  void add(ParamArray<T, N>& p) {
    Entry e;
    e.type = type_name<T>();
    e.length = N;
    e.description = p.description();
    e.unit = p.unit();
    e.hardware = p.hardware();
    e.set_element = [&p](size_t i, const std::string& t) {
      p.set(i, parse_param_text<T>(p.element(i).c_str(), t, p.lo(), p.hi()));
    };
    e.set = [&p](const std::string& t) {
      const auto items = split_array_text(p.name(), t, N);
      typename ParamArray<T, N>::Values v{};
      for (size_t i = 0; i < N; ++i)
        v[i] = parse_param_text<T>(p.element(i).c_str(), items[i], p.lo(), p.hi());
      p = v;
    };
    e.value = [&p] { return array_json(p.get()); };
    e.text = [&p] {
      std::string s;
      for (size_t i = 0; i < N; ++i) s += (i ? "," : "") + to_text(p[i]);
      return s;
    };
    e.default_value = array_json(p.default_value());
    e.range = {to_json_value(p.lo()), to_json_value(p.hi())};
    for (size_t i = 0; i < N; ++i)
      if (p.former(i)) former_[p.former(i)] = p.element(i);
    if (!entries_.emplace(p.name(), std::move(e)).second)
      throw std::logic_error(std::string("parameter ") + p.name() + " is declared twice");
  }

  // "match.npc[1]" -> "match.npc" and 1; any other name as it is and npos.
  // Throws std::invalid_argument for a malformed index ("match.npc[x]").
  static std::string split_element(const std::string& name, size_t& index);
  // Whether `name` is, in `params --json` (as sweeps read it), a parameter or an
  // element of one (within its length).
  static bool names_parameter(const nlohmann::json& params, const std::string& name);

  bool has(const std::string& name) const { return entries_.count(name) != 0; }
  const std::map<std::string, Entry>& entries() const { return entries_; }
  // "name=value" from the command line; `origin` says which option.
  void set_assignment(const std::string& assignment, const std::string& origin = "--set");
  // Throws std::invalid_argument naming the key and `origin`.
  void set(const std::string& name, const std::string& value, const std::string& origin);
  // A TOML file whose (dotted or nested) keys are parameter names; each
  // value's origin is "FILE:LINE", or "LABEL (FILE:LINE)" with a label.
  void load_toml(const std::string& path, const std::string& label = "");
  // {name: {value, default, unit, range, origin, hardware, desc}}.
  nlohmann::json effective() const;
  // Every parameter as TOML that load_toml reads back to the same tree
  // (the comment line above each gives unit, range and description).
  std::string to_toml() const;

 private:
  template <class T>
  static const char* type_name() {
    if constexpr (std::is_same_v<T, bool>) return "bool";
    else if constexpr (std::is_enum_v<T>) return "enum";
    else if constexpr (std::is_same_v<T, std::string>) return "string";
    else if constexpr (std::is_integral_v<T>) return sizeof(T) > 4 ? "int64" : "int";
    else return "real";
  }
  template <class T>
  static nlohmann::json to_json_value(const T& v) {
    if constexpr (std::is_enum_v<T>) return enum_name(v);
    else return v;
  }
  template <class T>
  static std::string to_text(const T& v) {
    if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
    else if constexpr (std::is_enum_v<T>) return enum_name(v);
    else if constexpr (std::is_same_v<T, std::string>) return v;
    else if constexpr (std::is_integral_v<T>) return std::to_string(v);
    else return real_text(static_cast<double>(v));
  }
  static std::string real_text(double v);
  template <class T, size_t N>
  static nlohmann::json array_json(const std::array<T, N>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const T& x : v) a.push_back(to_json_value(x));
    return a;
  }
  // "3,1,1" -> its n items; throws naming the parameter for another count.
  static std::vector<std::string> split_array_text(const char* name, const std::string& text, size_t n);
  Entry& find(const std::string& name, const std::string& origin);

  std::map<std::string, Entry> entries_;
  std::map<std::string, std::string> former_;  // a former scalar name -> "array[i]"
};

}  // namespace edflow
