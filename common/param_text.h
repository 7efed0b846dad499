// The one parser of parameter values, for every command and file format
// (TOML, --set, the sweep's --vary): the whole token must be the value;
// integers in decimal or 0x hex, range-checked on the wide value before
// it is narrowed to the parameter's type (4294968320 must not become 1024);
// reals finite (NaN passes no range check written as `v < lo || hi < v`,
// and a NaN bandwidth would change simulated time); booleans as
// true/false, on/off, yes/no or 1/0; enums by name. Errors throw
// std::invalid_argument naming the parameter and the text.
#pragma once
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "common/param.h"

namespace edflow {

namespace param_text_detail {

inline std::invalid_argument bad(const char* name, const std::string& text, const char* what) {
  return std::invalid_argument(std::string("parameter ") + name + ": '" + text + "' is not " + what);
}

// "-12", "4096", "0x1F": nothing before or after, no octal, no '+'.
inline bool integer_token(const std::string& t) {
  size_t i = t.empty() || t[0] != '-' ? 0 : 1;
  if (i >= t.size()) return false;
  const bool hex = t.size() > i + 2 && t[i] == '0' && (t[i + 1] == 'x' || t[i + 1] == 'X');
  for (size_t k = hex ? i + 2 : i; k < t.size(); ++k)
    if (!(hex ? std::isxdigit(static_cast<unsigned char>(t[k])) : std::isdigit(static_cast<unsigned char>(t[k]))))
      return false;
  return true;
}

}  // namespace param_text_detail

// Parses `text` for the parameter `name` of range [lo, hi].
template <class T>
T parse_param_text(const char* name, const std::string& text, T lo, T hi) {
  using param_text_detail::bad;
  if constexpr (std::is_same_v<T, bool>) {
    if (text == "true" || text == "on" || text == "yes" || text == "1") return true;
    if (text == "false" || text == "off" || text == "no" || text == "0") return false;
    throw bad(name, text, "a boolean (true/false, on/off, yes/no, 1/0)");
  } else if constexpr (std::is_enum_v<T>) {
    return parse_enum<T>(name, text);
  } else if constexpr (std::is_same_v<T, std::string>) {
    (void)lo, (void)hi;  // the Param checks its own range on assignment
    return text;
  } else if constexpr (std::is_integral_v<T>) {
    static_assert(std::is_signed_v<T>, "unsigned parameters: add a branch with strtoull");
    if (!param_text_detail::integer_token(text)) throw bad(name, text, "an integer (decimal or 0x hex)");
    errno = 0;
    const bool neg = text[0] == '-';
    const bool hex = text.size() > (neg ? 3u : 2u) && (text[neg ? 2 : 1] == 'x' || text[neg ? 2 : 1] == 'X');
    const long long v = std::strtoll(text.c_str(), nullptr, hex ? 16 : 10);
    if (errno == ERANGE || v < static_cast<long long>(lo) || v > static_cast<long long>(hi)) {
      throw std::invalid_argument(std::string("parameter ") + name + " = " + text + " is outside [" +
                                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return static_cast<T>(v);
  } else {
    const bool lead_space = !text.empty() && std::isspace(static_cast<unsigned char>(text[0]));
    char* end = nullptr;
    errno = 0;
    const double v = text.empty() || lead_space ? 0.0 : std::strtod(text.c_str(), &end);
    if (text.empty() || lead_space || *end != '\0') throw bad(name, text, "a number");
    if (!std::isfinite(v) || errno == ERANGE)
      throw bad(name, text, "a finite number (NaN and infinities are refused)");
    if (!(static_cast<double>(lo) <= v && v <= static_cast<double>(hi))) {
      std::ostringstream msg;
      msg << "parameter " << name << " = " << text << " is outside [" << lo << ", " << hi << "]";
      throw std::invalid_argument(msg.str());
    }
    return static_cast<T>(v);
  }
}

}  // namespace edflow
