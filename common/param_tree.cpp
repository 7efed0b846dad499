#include "common/param_tree.h"

#include <cstdio>
#include <stdexcept>

#include "common/strict_toml.h"

namespace edflow {

std::string ParamTree::real_text(double v) {
  // Shortest text that reads back to the same double, with a '.' or an
  // exponent so TOML keeps it a float.
  char buf[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

void ParamTree::set(const std::string& name, const std::string& value, const std::string& origin) {
  auto it = entries_.find(name);
  if (it == entries_.end())
    throw std::invalid_argument("unknown parameter '" + name + "'" +
                                (origin.empty() ? "" : " (" + origin + ")") +
                                "; `edflow-vp params` lists them");
  try {
    it->second.set(value);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(origin.empty() ? e.what() : origin + ": " + e.what());
  }
  it->second.origin = origin;
}

void ParamTree::set_assignment(const std::string& a, const std::string& origin) {
  const auto eq = a.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument(origin + " expects name=value, got '" + a + "'");
  set(a.substr(0, eq), a.substr(eq + 1), origin);
}

void ParamTree::load_toml(const std::string& path, const std::string& label) {
  const TomlFile file = TomlFile::parse(path);
  std::function<void(const toml::table&, const std::string&)> walk =
      [&](const toml::table& t, const std::string& prefix) {
        for (auto& [k, v] : t) {
          const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
          const std::string at = file.where(v);
          const std::string origin = label.empty() ? at : label + " (" + at + ")";
          if (auto sub = v.as_table()) {
            walk(*sub, key);
            continue;
          }
          try {
            // TOML's own types become the text the one parser reads: a TOML
            // float nan or inf is refused there, like the same text after --set.
            set(key, value_text(v), origin);
          } catch (const std::invalid_argument& e) {
            const std::string msg = e.what();
            throw std::invalid_argument(msg.rfind(origin, 0) == 0 ? msg : origin + ": " + msg);
          }
        }
      };
  walk(file.root, "");
}

nlohmann::json ParamTree::effective() const {
  nlohmann::json out = nlohmann::json::object();
  for (auto& [name, e] : entries_) {
    out[name] = {{"value", e.value()},   {"default", e.default_value}, {"unit", unit_name(e.unit)},
                 {"range", e.range},     {"origin", e.origin},         {"hardware", hw_name(e.hardware)},
                 {"desc", e.description}};
  }
  return out;
}

static std::string toml_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string ParamTree::to_toml() const {
  std::string out = "# edflow-vp parameters (`edflow-vp params --toml`); every key reads back with -c\n";
  for (auto& [name, e] : entries_) {
    const std::string unit = unit_name(e.unit);
    const std::string range =
        e.type == "string" ? "printable ASCII" : "range " + e.range[0].dump() + " .. " + e.range[1].dump();
    out += "\n# " + e.description + (unit.empty() ? "" : " [" + unit + "]") + "; " + range +
           "; hardware: " + hw_name(e.hardware) + "\n";
    const std::string v = e.text();
    out += name + " = " + (e.type == "enum" || e.type == "string" ? toml_quoted(v) : v) + "\n";
  }
  return out;
}

}  // namespace edflow
