#include "platforms/davis346zynq/ps/ps_console_script.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "platforms/davis346zynq/script_time.h"

namespace edflow::davis {

namespace {

const std::map<std::string, char> kSet{{"k", 'j'}, {"sfast_threshold", 's'}, {"target", 'n'},
                                       {"events_per_packet", 'w'}, {"sd_file", 'x'}};
const std::map<std::string, char> kToggle{{"abmof_mode", 'g'}, {"sfast_output", 'q'},
                                          {"feedback", 'l'}, {"verbose", 'v'}, {"play_mode", 'b'}};
const std::map<std::string, char> kShow{
    {"event_rate", 'e'},      {"k", 'i'},          {"feedback", 'k'},
    {"target", 'm'},          {"corner_ratio", 'o'}, {"sfast_threshold", 'r'},
    {"sfast_area_threshold", 't'}, {"play_mode", 'a'}, {"display_mode", 'c'},
    {"events_per_packet", 'u'}, {"menu", 'h'}};
const std::map<std::string, char> kReset{{"max_event_rate", 'f'}, {"max_corner_ratio", 'p'}};

std::string unquote(const std::string& s, const std::string& where) {
  if (s.size() < 2 || s.front() != '"' || s.back() != '"')
    throw std::invalid_argument(where + ": keys needs a quoted string, e.g. keys \"j1000\\r\"");
  std::string out;
  for (size_t i = 1; i + 1 < s.size(); ++i) {
    char c = s[i];
    if (c == '\\' && i + 2 < s.size()) {
      const char e = s[++i];
      c = e == 'r' ? '\r' : e == 'n' ? '\n' : e == 't' ? '\t' : e;
    }
    out += c;
  }
  return out;
}

char lookup(const std::map<std::string, char>& m, const std::string& what, const std::string& verb,
            const std::string& where) {
  auto it = m.find(what);
  if (it != m.end()) return it->second;
  std::string names;
  for (auto& [n, k] : m) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument(where + ": unknown '" + verb + " " + what + "' (known: " + names + ")");
}

std::string action_keys(std::istringstream& in, const std::string& rest, const std::string& where) {
  std::string verb, what;
  in >> verb >> what;
  if (verb == "keys") {
    const size_t q = rest.find('"');
    if (q == std::string::npos) return unquote("", where);  // throws with the usage
    std::string quoted = rest.substr(q);
    quoted.erase(quoted.find_last_not_of(" \t\r") + 1);
    return unquote(quoted, where);
  }
  if (verb == "key" && what.size() == 1) return what;
  if (verb == "set") {
    long long v = -1;
    if (!(in >> v) || v < 0) throw std::invalid_argument(where + ": 'set " + what + "' needs a value >= 0");
    std::string keys(1, lookup(kSet, what, verb, where));
    keys += std::to_string(v);
    keys += '\r';
    return keys;
  }
  if (verb == "toggle") return std::string(1, lookup(kToggle, what, verb, where));
  if (verb == "cycle" && what == "display_mode") return "d";
  if (verb == "show") return std::string(1, lookup(kShow, what, verb, where));
  if (verb == "reset") return std::string(1, lookup(kReset, what, verb, where));
  throw std::invalid_argument(where + ": unknown action '" + verb + "' (keys, key, set, toggle, cycle, show, reset)");
}

}  // namespace

std::vector<ScriptEntry> parse_console_script(const std::string& text, const std::string& origin) {
  std::vector<ScriptEntry> out;
  std::istringstream lines(text);
  std::string line;
  for (int n = 1; std::getline(lines, line); ++n) {
    const std::string where = origin + ":" + std::to_string(n);
    std::string body = line;
    bool quoted = false;  // '#' inside a quoted key string is a key
    for (size_t i = 0; i < body.size(); ++i) {
      if (body[i] == '"' && (i == 0 || body[i - 1] != '\\')) quoted = !quoted;
      if (body[i] == '#' && !quoted) {
        body.erase(i);
        break;
      }
    }
    if (body.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream in(body);
    std::string at, time, unit;
    if (!(in >> at >> time >> unit) || at != "at")
      throw std::invalid_argument(where + ": expected 'at <time> <us|ms|s> <action>'");
    ScriptEntry e;
    e.at = script_time(time, unit, where);
    std::string rest;
    std::getline(in, rest);
    std::istringstream act(rest);
    e.keys = action_keys(act, rest, where);
    e.text = body.substr(body.find_first_not_of(" \t"));
    e.line = n;
    out.push_back(std::move(e));
  }
  std::stable_sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.at < b.at; });
  return out;
}

std::vector<ScriptEntry> load_console_script(const std::string& path) {
  if (std::filesystem::is_directory(path))
    throw std::invalid_argument("console script " + path + " is a folder, not a file");
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot open console script " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_console_script(ss.str(), path);
}

}  // namespace edflow::davis
