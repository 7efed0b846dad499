#include "apps/sweep/toml_strict.h"

#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace edflow::sweep {

TomlFile TomlFile::parse(const std::string& path) {
  TomlFile f;
  f.path = path;
  try {
    f.root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw std::invalid_argument(fmt::format("{}:{}:{}: {}", path, b.line, b.column, e.description()));
  }
  return f;
}

std::string TomlFile::where(const toml::node& n) const {
  return fmt::format("{}:{}", path, n.source().begin.line);
}

void TomlFile::fail(const toml::node& n, const std::string& what) const {
  throw std::invalid_argument(where(n) + ": " + what);
}

void TomlFile::only(const toml::table& t, std::initializer_list<std::string_view> known,
                    const std::string& section) const {
  for (const auto& [k, v] : t) {
    bool ok = false;
    for (auto name : known) ok = ok || k.str() == name;
    if (ok) continue;
    std::string list;
    for (auto name : known) list += (list.empty() ? "" : ", ") + std::string(name);
    fail(v, fmt::format("unknown key '{}' in {} (known: {})", k.str(), section, list));
  }
}

const toml::table* TomlFile::table(const toml::table& t, std::string_view key) const {
  const toml::node* n = t.get(key);
  if (!n) return nullptr;
  if (!n->is_table()) fail(*n, fmt::format("'{}' must be a table", key));
  return n->as_table();
}

const toml::array* TomlFile::array(const toml::table& t, std::string_view key) const {
  const toml::node* n = t.get(key);
  if (!n) return nullptr;
  if (!n->is_array()) fail(*n, fmt::format("'{}' must be an array", key));
  return n->as_array();
}

std::optional<std::string> TomlFile::text(const toml::table& t, std::string_view key) const {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  if (!n->is_string()) fail(*n, fmt::format("'{}' must be a string", key));
  return n->as_string()->get();
}

std::optional<double> TomlFile::number(const toml::table& t, std::string_view key) const {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  if (n->is_integer()) return static_cast<double>(n->as_integer()->get());
  if (n->is_floating_point()) return n->as_floating_point()->get();
  fail(*n, fmt::format("'{}' must be a number", key));
}

std::optional<bool> TomlFile::flag(const toml::table& t, std::string_view key) const {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  if (!n->is_boolean()) fail(*n, fmt::format("'{}' must be true or false", key));
  return n->as_boolean()->get();
}

std::string value_text(const toml::node& n) {
  if (n.is_string()) return n.as_string()->get();
  if (n.is_integer()) return std::to_string(n.as_integer()->get());
  if (n.is_floating_point()) return fmt::format("{}", n.as_floating_point()->get());
  if (n.is_boolean()) return n.as_boolean()->get() ? "true" : "false";
  // An array parameter's value, as --set writes it: [3, 1, 1] -> "3,1,1".
  if (const toml::array* a = n.as_array(); a && !a->empty()) {
    std::string s;
    for (size_t i = 0; i < a->size(); ++i) {
      const toml::node& x = *a->get(i);
      if (x.is_array()) throw std::invalid_argument(fmt::format("line {}: an array of arrays is not a value", x.source().begin.line));
      s += (i ? "," : "") + value_text(x);
    }
    return s;
  }
  throw std::invalid_argument(fmt::format("line {}: a value must be a string, number or boolean, not a {}",
                                          n.source().begin.line, n.is_table() ? "table" : "array"));
}

}  // namespace edflow::sweep
