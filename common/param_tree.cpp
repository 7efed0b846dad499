#include "common/param_tree.h"

#include <cstdio>
#include <map>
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

std::string ParamTree::split_element(const std::string& name, size_t& index) {
  index = std::string::npos;
  const auto open = name.find('[');
  if (open == std::string::npos) return name;
  const std::string digits = name.substr(open + 1, name.size() - open - 2);
  if (name.back() != ']' || digits.empty() || digits.size() > 4 ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("parameter '" + name + "': an element is written name[i], i a number from 0");
  index = std::stoul(digits);
  return name.substr(0, open);
}

bool ParamTree::names_parameter(const nlohmann::json& params, const std::string& name) {
  size_t i = 0;
  std::string base;
  try {
    base = split_element(name, i);
  } catch (const std::invalid_argument&) {
    return false;
  }
  if (!params.contains(base)) return false;
  if (i == std::string::npos) return true;
  const auto& v = params[base]["value"];
  return v.is_array() && i < v.size();
}

std::vector<std::string> ParamTree::split_array_text(const char* name, const std::string& text, size_t n) {
  std::vector<std::string> items;
  for (size_t start = 0;;) {
    const auto comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (!text.empty() && text[0] == '[')
    throw std::invalid_argument(std::string("parameter ") + name + ": '" + text +
                                "': on the command line an array is written without brackets, e.g. " +
                                name + "=3,1,1 (in TOML " + name + " = [3, 1, 1])");
  if (items.size() != n)
    throw std::invalid_argument(std::string("parameter ") + name + ": '" + text + "' has " +
                                std::to_string(items.size()) + " values; it holds " + std::to_string(n) +
                                " (one per instance, comma-separated), or set one element as " + name +
                                "[i]=v");
  return items;
}

ParamTree::Entry& ParamTree::find(const std::string& name, const std::string& origin) {
  const std::string at = origin.empty() ? "" : " (" + origin + ")";
  auto it = entries_.find(name);
  if (it != entries_.end()) return it->second;
  auto former = former_.find(name);
  if (former != former_.end())
    throw std::invalid_argument("parameter '" + name + "'" + at + " is now " + former->second +
                                ": per-scale values are one array parameter (`edflow-vp params` lists them)");
  throw std::invalid_argument("unknown parameter '" + name + "'" + at + "; `edflow-vp params` lists them");
}

void ParamTree::set(const std::string& name, const std::string& value, const std::string& origin) {
  size_t index = 0;
  const std::string base = split_element(name, index);
  Entry& e = find(base, origin);
  if (index != std::string::npos && e.length == 0)
    throw std::invalid_argument("parameter " + base + (origin.empty() ? "" : " (" + origin + ")") +
                                " has one value, not elements: set it as " + base + "=v");
  if (index != std::string::npos && index >= e.length)
    throw std::invalid_argument("parameter " + name + (origin.empty() ? "" : " (" + origin + ")") +
                                ": the index is outside [0, " + std::to_string(e.length - 1) + "]");
  try {
    if (index == std::string::npos) e.set(value);
    else e.set_element(index, value);
  } catch (const std::invalid_argument& ex) {
    throw std::invalid_argument(origin.empty() ? ex.what() : origin + ": " + ex.what());
  }
  e.origin = origin;
}

void ParamTree::set_assignment(const std::string& a, const std::string& origin) {
  const auto eq = a.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument(origin + " expects name=value, got '" + a + "'");
  set(a.substr(0, eq), a.substr(eq + 1), origin);
}

namespace {

// What one file has set so far, to refuse a second setting of one value:
// TOML refuses a repeated key, but `npc = [...]` and `"npc[1]" = v`, or
// `"usb.fifo_depth" = v` and `[usb] fifo_depth = w`, are different keys
// for one value, of which the later silently won.
class SetOnce {
 public:
  // Throws naming the earlier place if `name` (base, or base[index]) was set.
  void claim(const std::string& base, size_t index, const std::string& name, const std::string& at) {
    auto& seen = by_base_[base];
    const auto clash = index == std::string::npos ? seen.begin() : seen.find(std::string::npos);
    const auto same = seen.find(index);
    const auto other = clash != seen.end() ? clash : same;
    if (other != seen.end())
      throw std::invalid_argument(name + " is set twice in this file (also by " + other->second.first + " at " +
                                  other->second.second + ")");
    seen[index] = {name, at};
  }

 private:
  // Per parameter: what set it (npos: the whole value), by whom and where.
  std::map<std::string, std::map<size_t, std::pair<std::string, std::string>>> by_base_;
};

}  // namespace

void ParamTree::load_toml(const std::string& path, const std::string& label) {
  const TomlFile file = TomlFile::parse(path);
  SetOnce once;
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
            size_t index = 0;
            const std::string base = split_element(key, index);
            once.claim(base, index, key, at);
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

static std::string toml_value(const ParamTree::Entry& e) {
  const bool quoted = e.type == "enum" || e.type == "string";
  if (e.length == 0) return quoted ? toml_quoted(e.text()) : e.text();
  std::string out = "[";
  size_t start = 0;
  const std::string t = e.text();
  for (size_t i = 0; i < e.length; ++i) {
    const auto comma = t.find(',', start);
    const std::string item = t.substr(start, comma - start);
    out += (i ? ", " : "") + (quoted ? toml_quoted(item) : item);
    start = comma + 1;
  }
  return out + "]";
}

std::string ParamTree::to_toml() const {
  std::string out = "# edflow-vp parameters (`edflow-vp params --toml`); every key reads back with -c\n";
  for (auto& [name, e] : entries_) {
    const std::string unit = unit_name(e.unit);
    const std::string range =
        e.type == "string" ? "printable ASCII" : "range " + e.range[0].dump() + " .. " + e.range[1].dump();
    out += "\n# " + e.description + (unit.empty() ? "" : " [" + unit + "]") + "; " + range +
           (e.length ? " (each of " + std::to_string(e.length) + ")" : "") + "; hardware: " + hw_name(e.hardware) + "\n";
    out += name + " = " + toml_value(e) + "\n";
  }
  return out;
}

}  // namespace edflow
