#include "common/strict_toml.h"

#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace edflow {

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

TomlFile TomlFile::parse_text(std::string_view text, const std::string& where) {
  TomlFile f;
  f.path = where;
  try {
    f.root = toml::parse(text, where);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw std::invalid_argument(fmt::format("{}:{}:{}: {}", where, b.line, b.column, e.description()));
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

std::optional<int64_t> TomlFile::integer(const toml::table& t, std::string_view key) const {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  if (!n->is_integer()) fail(*n, fmt::format("'{}' must be an integer", key));
  return n->as_integer()->get();
}

const toml::node& TomlFile::need(const toml::table& t, std::string_view key, const std::string& section) const {
  const toml::node* n = t.get(key);
  if (!n) {
    const auto line = t.source().begin.line;  // 0 for the root table
    throw std::invalid_argument(fmt::format("{}{}: missing key '{}' in {}", path,
                                            line ? ":" + std::to_string(line) : "", key, section));
  }
  return *n;
}

std::optional<bool> TomlFile::flag(const toml::table& t, std::string_view key) const {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  if (!n->is_boolean()) fail(*n, fmt::format("'{}' must be true or false", key));
  return n->as_boolean()->get();
}

TomlSection::TomlSection(const TomlFile& file, const toml::table& table, std::string name)
    : file_(file), table_(table), name_(std::move(name)) {}

std::string TomlSection::name(const std::string& key) const {
  return name_.empty() ? key : name_ + "." + key;
}

void TomlSection::fail(const std::string& key, const std::string& what) const {
  const toml::node* n = table_.get(key);
  const auto line = (n ? n->source() : table_.source()).begin.line;  // 0: the root, or a text
  throw std::invalid_argument(fmt::format("{}{}: key '{}': {}", file_.path, line ? ":" + std::to_string(line) : "",
                                          name(key), what));
}

bool TomlSection::has(const std::string& key) const { return table_.contains(key); }

const toml::node* TomlSection::get(const std::string& key, bool required) const {
  const toml::node* n = table_.get(key);
  if (!n && required) fail(key, "missing (required)");
  return n;
}

double TomlSection::number(const std::string& key, std::optional<double> fallback) {
  used_.insert(key);
  const toml::node* n = get(key, !fallback);
  if (!n) return *fallback;
  if (auto v = n->value<double>(); v && (n->is_floating_point() || n->is_integer())) return *v;
  fail(key, "expected a number");
}

int64_t TomlSection::integer(const std::string& key, std::optional<int64_t> fallback) {
  used_.insert(key);
  const toml::node* n = get(key, !fallback);
  if (!n) return *fallback;
  if (!n->is_integer()) fail(key, "expected an integer");
  return *n->value<int64_t>();
}

bool TomlSection::boolean(const std::string& key, std::optional<bool> fallback) {
  used_.insert(key);
  const toml::node* n = get(key, !fallback);
  if (!n) return *fallback;
  if (!n->is_boolean()) fail(key, "expected true or false");
  return *n->value<bool>();
}

std::string TomlSection::string(const std::string& key, std::optional<std::string> fallback) {
  used_.insert(key);
  const toml::node* n = get(key, !fallback);
  if (!n) return *fallback;
  if (!n->is_string()) fail(key, "expected a string");
  return *n->value<std::string>();
}

static std::optional<std::array<double, 2>> as_pair(const toml::node& n) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 2) return std::nullopt;
  std::array<double, 2> out{};
  for (size_t i = 0; i < 2; ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_integer() && !e.is_floating_point()) return std::nullopt;
    out[i] = *e.value<double>();
  }
  return out;
}

std::array<double, 2> TomlSection::pair(const std::string& key,
                                        std::optional<std::array<double, 2>> fallback) {
  used_.insert(key);
  const toml::node* n = get(key, !fallback);
  if (!n) return *fallback;
  auto p = as_pair(*n);
  if (!p) fail(key, "expected an array of two numbers");
  return *p;
}

std::vector<std::array<double, 2>> TomlSection::pairs(const std::string& key) {
  used_.insert(key);
  const toml::array* a = get(key, true)->as_array();
  if (!a) fail(key, "expected an array of [x, y] pairs");
  std::vector<std::array<double, 2>> out;
  for (const toml::node& e : *a) {
    auto p = as_pair(e);
    if (!p) fail(key, "expected an array of [x, y] pairs");
    out.push_back(*p);
  }
  return out;
}

TomlSection* TomlSection::table(const std::string& key, bool optional) {
  used_.insert(key);
  const toml::node* n = get(key, !optional);
  if (!n) return nullptr;
  const toml::table* t = n->as_table();
  if (!t) fail(key, "expected a table");
  children_.push_back(std::make_unique<TomlSection>(file_, *t, name(key)));
  return children_.back().get();
}

std::vector<TomlSection*> TomlSection::tables(const std::string& key) {
  used_.insert(key);
  std::vector<TomlSection*> out;
  const toml::node* n = get(key, false);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) fail(key, "expected an array of tables ([[...]])");
  size_t i = 0;
  for (const toml::node& e : *a) {
    children_.push_back(
        std::make_unique<TomlSection>(file_, *e.as_table(), fmt::format("{}[{}]", name(key), i++)));
    out.push_back(children_.back().get());
  }
  return out;
}

void TomlSection::finish() const {
  for (const auto& [k, v] : table_) {
    std::string key(k.str());
    if (!used_.contains(key)) fail(key, "unknown key");
  }
  for (const auto& c : children_) c->finish();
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
      if (x.is_array() || x.is_table())
        throw std::invalid_argument(fmt::format("line {}: an array of arrays or tables is not a value",
                                                x.source().begin.line));
      // Two appends, not (i ? "," : "") + ...: GCC 12's -Wrestrict false
      // positive on the inlined insert at 0 of const char* + std::string&&.
      if (i) s += ',';
      s += value_text(x);
    }
    return s;
  }
  throw std::invalid_argument(fmt::format("line {}: a value must be a string, number or boolean, not a {}",
                                          n.source().begin.line, n.is_table() ? "table" : "array"));
}

}  // namespace edflow
