// The one strict TOML reader (toml++) of every file the tool reads: the
// parameter tree (-c, variants), scenarios, sweeps, synthetic scenes and
// power profiles. An unknown key, a missing one or a value of the wrong
// type is an error naming the file and line (STYLE.md 7: a typo never
// silently falls back to a default).
#pragma once
#include <array>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace edflow {

struct TomlFile {
  std::string path;
  toml::table root;
  // Syntax errors name path:line:column.
  static TomlFile parse(const std::string& path);
  // The same for a text that is not a file (`where` names it in messages).
  static TomlFile parse_text(std::string_view text, const std::string& where);

  std::string where(const toml::node& n) const;   // "file:line"
  [[noreturn]] void fail(const toml::node& n, const std::string& what) const;
  // Every key of `t` must be in `known` ("[section]" names it in the message).
  void only(const toml::table& t, std::initializer_list<std::string_view> known, const std::string& section) const;

  // Absent: nullopt (or null); present with another type: an error.
  const toml::table* table(const toml::table& t, std::string_view key) const;
  const toml::array* array(const toml::table& t, std::string_view key) const;
  std::optional<std::string> text(const toml::table& t, std::string_view key) const;
  std::optional<double> number(const toml::table& t, std::string_view key) const;
  std::optional<int64_t> integer(const toml::table& t, std::string_view key) const;
  std::optional<bool> flag(const toml::table& t, std::string_view key) const;
  // A key that must be there: absent is an error naming it and its section.
  const toml::node& need(const toml::table& t, std::string_view key, const std::string& section) const;
};

// One table of a TomlFile read key by key, each with its default: finish()
// turns any key nobody read (here or in a sub-table) into an error naming
// it, so a reader need not list its keys twice. Errors name file:line and
// the dotted key ("scene.velocity_pps").
class TomlSection {
 public:
  TomlSection(const TomlFile& file, const toml::table& table, std::string name);

  bool has(const std::string& key) const;
  double number(const std::string& key, std::optional<double> fallback = {});
  int64_t integer(const std::string& key, std::optional<int64_t> fallback = {});
  bool boolean(const std::string& key, std::optional<bool> fallback = {});
  std::string string(const std::string& key, std::optional<std::string> fallback = {});
  // A two-number array such as velocity_pps = [90.5, 0.0].
  std::array<double, 2> pair(const std::string& key, std::optional<std::array<double, 2>> fallback = {});
  // An array of two-number arrays (polygon vertices).
  std::vector<std::array<double, 2>> pairs(const std::string& key);
  // A sub-table; required unless optional is true (then nullptr when absent).
  TomlSection* table(const std::string& key, bool optional = false);
  // An array of tables ([[scene.shape]]).
  std::vector<TomlSection*> tables(const std::string& key);

  void finish() const;
  // A wrong value: the message names the key (and its line when present).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  const toml::node* get(const std::string& key, bool required) const;
  std::string name(const std::string& key) const;

  const TomlFile& file_;
  const toml::table& table_;
  std::string name_;
  std::set<std::string> used_;
  std::vector<std::unique_ptr<TomlSection>> children_;
};

// A parameter or option value as the command line spells it: 3, 0.5, true,
// "text" (a float in its shortest form that reads back to the same double).
std::string value_text(const toml::node& n);

}  // namespace edflow
