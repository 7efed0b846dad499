#include "sim/config_binder.h"

#include <cstdlib>
#include <stdexcept>

#include <toml++/toml.h>

namespace edflow::sim {

long long ConfigBinder::parse_integer(const char* name, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 0);
  if (text.empty() || *end != '\0' || errno)
    throw std::invalid_argument(std::string("parameter ") + name + ": '" + text +
                                "' is not an integer");
  return v;
}

double ConfigBinder::parse_real(const char* name, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno)
    throw std::invalid_argument(std::string("parameter ") + name + ": '" + text +
                                "' is not a number");
  return v;
}

void ConfigBinder::set(const std::string& name, const std::string& value,
                       const std::string& where) {
  auto it = entries_.find(name);
  if (it == entries_.end())
    throw std::invalid_argument("unknown parameter '" + name + "'" +
                                (where.empty() ? "" : " (" + where + ")") +
                                "; `edflow-vp params` lists them");
  try {
    it->second.set(value);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where.empty() ? e.what() : where + ": " + e.what());
  }
}

void ConfigBinder::set_assignment(const std::string& a) {
  const auto eq = a.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--set expects name=value, got '" + a + "'");
  set(a.substr(0, eq), a.substr(eq + 1), "--set");
}

static std::string node_text(const toml::node& n) {
  if (auto v = n.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = n.as_integer()) return std::to_string(v->get());
  if (auto v = n.as_floating_point()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v->get());
    return buf;
  }
  if (auto v = n.as_string()) return v->get();
  throw std::invalid_argument("unsupported value type");
}

void ConfigBinder::load_toml(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(path + ":" + std::to_string(e.source().begin.line) + ": " +
                                std::string(e.description()));
  }
  std::function<void(const toml::table&, const std::string&)> walk =
      [&](const toml::table& t, const std::string& prefix) {
        for (auto& [k, v] : t) {
          const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
          const std::string where = path + ":" + std::to_string(v.source().begin.line);
          if (auto sub = v.as_table()) {
            walk(*sub, key);
            continue;
          }
          try {
            set(key, node_text(v), where);
          } catch (const std::invalid_argument& e) {
            const std::string msg = e.what();
            throw std::invalid_argument(msg.rfind(where, 0) == 0 ? msg : where + ": " + msg);
          }
        }
      };
  walk(root, "");
}

nlohmann::json ConfigBinder::effective() const {
  nlohmann::json out = nlohmann::json::object();
  for (auto& [name, e] : entries_)
    out[name] = {{"value", e.value()}, {"default", e.default_value}, {"range", e.range},
                 {"desc", e.description}};
  return out;
}

}  // namespace edflow::sim
