#include "synth/strict_toml.h"

#include <fmt/format.h>

namespace edflow::synth {

StrictTable::StrictTable(const toml::table& table, std::string source, std::string path)
    : table_(table), source_(std::move(source)), path_(std::move(path)) {}

std::string StrictTable::name(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void StrictTable::fail(const std::string& key, const std::string& what) const {
  throw SpecError(fmt::format("{}: key '{}': {}", source_, name(key), what));
}

bool StrictTable::has(const std::string& key) const { return table_.contains(key); }

const toml::node* StrictTable::get(const std::string& key, bool required) const {
  const toml::node* n = table_.get(key);
  if (!n && required) fail(key, "missing (required)");
  return n;
}

double StrictTable::number(const std::string& key, std::optional<double> fallback) {
  used_.insert(key);
  const toml::node* n = get(key, !fallback);
  if (!n) return *fallback;
  if (auto v = n->value<double>(); v && (n->is_floating_point() || n->is_integer())) return *v;
  fail(key, "expected a number");
}

int64_t StrictTable::integer(const std::string& key, std::optional<int64_t> fallback) {
  used_.insert(key);
  const toml::node* n = get(key, !fallback);
  if (!n) return *fallback;
  if (!n->is_integer()) fail(key, "expected an integer");
  return *n->value<int64_t>();
}

bool StrictTable::boolean(const std::string& key, std::optional<bool> fallback) {
  used_.insert(key);
  const toml::node* n = get(key, !fallback);
  if (!n) return *fallback;
  if (!n->is_boolean()) fail(key, "expected true or false");
  return *n->value<bool>();
}

std::string StrictTable::string(const std::string& key, std::optional<std::string> fallback) {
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

std::array<double, 2> StrictTable::pair(const std::string& key,
                                        std::optional<std::array<double, 2>> fallback) {
  used_.insert(key);
  const toml::node* n = get(key, !fallback);
  if (!n) return *fallback;
  auto p = as_pair(*n);
  if (!p) fail(key, "expected an array of two numbers");
  return *p;
}

std::vector<std::array<double, 2>> StrictTable::pairs(const std::string& key) {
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

StrictTable* StrictTable::table(const std::string& key, bool optional) {
  used_.insert(key);
  const toml::node* n = get(key, !optional);
  if (!n) return nullptr;
  const toml::table* t = n->as_table();
  if (!t) fail(key, "expected a table");
  children_.push_back(std::make_unique<StrictTable>(*t, source_, name(key)));
  return children_.back().get();
}

std::vector<StrictTable*> StrictTable::tables(const std::string& key) {
  used_.insert(key);
  std::vector<StrictTable*> out;
  const toml::node* n = get(key, false);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) fail(key, "expected an array of tables ([[...]])");
  size_t i = 0;
  for (const toml::node& e : *a) {
    children_.push_back(
        std::make_unique<StrictTable>(*e.as_table(), source_, fmt::format("{}[{}]", name(key), i++)));
    out.push_back(children_.back().get());
  }
  return out;
}

void StrictTable::finish() const {
  for (const auto& [k, v] : table_) {
    std::string key(k.str());
    if (!used_.contains(key)) fail(key, "unknown key");
  }
  for (const auto& c : children_) c->finish();
}

toml::table parse_toml_file(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw SpecError(fmt::format("{}:{}:{}: {}", path, e.source().begin.line,
                                e.source().begin.column, e.description()));
  }
}

}  // namespace edflow::synth
