// Strict reading of the scenario and sweep files (toml++): an unknown key
// or a value of the wrong type is an error naming the file and line, so a
// typo never silently falls back to a default.
#pragma once
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <toml++/toml.h>

namespace edflow::sweep {

struct TomlFile {
  std::string path;
  toml::table root;
  static TomlFile parse(const std::string& path);  // syntax errors name file:line:column

  std::string where(const toml::node& n) const;   // "file:line"
  [[noreturn]] void fail(const toml::node& n, const std::string& what) const;
  // Every key of `t` must be in `known` ("[section]" names it in the message).
  void only(const toml::table& t, std::initializer_list<std::string_view> known, const std::string& section) const;

  const toml::table* table(const toml::table& t, std::string_view key) const;  // null if absent
  const toml::array* array(const toml::table& t, std::string_view key) const;
  std::optional<std::string> text(const toml::table& t, std::string_view key) const;
  std::optional<double> number(const toml::table& t, std::string_view key) const;
  std::optional<bool> flag(const toml::table& t, std::string_view key) const;
};

// A parameter or option value as the command line spells it: 3, 0.5, true, "text".
std::string value_text(const toml::node& n);

}  // namespace edflow::sweep
