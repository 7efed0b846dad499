// The time of a script line ("at <number> <us|ms|s> ..."), checked against
// what the parser made of it: the console and USB control scripts share
// the syntax, so they share the check.
#pragma once
#include <cctype>
#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>

#include "fuzz/fuzz_input.h"
#include "sim/time.h"

namespace edflow::fuzz {

inline void check_script_time(sim::Tick at, const std::string& text) {
  const char* p = text.c_str();
  while (std::isspace(static_cast<unsigned char>(*p))) ++p;  // the parsers' >> skips \v, \f, \r too
  if (std::strncmp(p, "at", 2) != 0) broken("'" + text + "' was accepted without 'at'");
  p += 2;
  char* end = nullptr;
  const long double v = std::strtold(p, &end);
  if (end == p) broken("'" + text + "' was accepted without a time");
  if (*end == '\0' && end != text.c_str() + text.size())
    broken("'" + text + "' was accepted with a NUL byte in its time");
  while (std::isspace(static_cast<unsigned char>(*end))) ++end;
  const std::string unit(end, end + std::min<size_t>(2, std::strlen(end)));
  const long double scale = unit == "us" ? 1e6L : unit == "ms" ? 1e9L : 1e12L;
  const long double ps = v * scale;
  if (!std::isfinite(ps) || ps < 0 || ps >= 0x1p64L)
    broken("'" + text + "' was accepted, but its time does not fit the simulated clock");
  if (std::fabs(static_cast<long double>(at) - ps) > 1 + ps * 1e-12L)
    broken("'" + text + "': scheduled at " + std::to_string(at) + " ps, not at the time it says");
}

}  // namespace edflow::fuzz
