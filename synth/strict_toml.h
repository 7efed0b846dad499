// A strict view of a TOML table: every key a scene spec may hold is read
// through it, and finish() turns any key nobody read into an error that
// names it (STYLE.md 7: unknown keys are errors, never silently ignored).
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace edflow::synth {

// A wrong scene specification: the message names the file and the key.
class SpecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StrictTable {
 public:
  // path is the dotted name of this table for messages ("" for the root).
  StrictTable(const toml::table& table, std::string source, std::string path);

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
  StrictTable* table(const std::string& key, bool optional = false);
  // An array of tables ([[scene.shape]]).
  std::vector<StrictTable*> tables(const std::string& key);

  // Throws SpecError naming the first key (here or in any sub-table) that
  // was never read.
  void finish() const;

  // A value outside its range: the message names the key and the range.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  const toml::node* get(const std::string& key, bool required) const;
  std::string name(const std::string& key) const;

  const toml::table& table_;
  std::string source_;
  std::string path_;
  std::set<std::string> used_;
  std::vector<std::unique_ptr<StrictTable>> children_;
};

// Parses a TOML file; syntax errors become SpecError with line and column.
toml::table parse_toml_file(const std::string& path);

}  // namespace edflow::synth
