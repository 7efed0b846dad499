// The "at <time> <us|ms|s>" of the console scripts (ps_console_script.h)
// and the USB control files (usb_control_script.h): a finite number >= 0,
// the whole token, within the simulated time's range (2^64 ps, 213 days).
// Anything else (inf, nan, -1, 1e300, 5x) is an error naming the file and
// line (`where`).
#pragma once
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/time.h"

namespace edflow::davis {

inline sim::Tick script_time(const std::string& number, const std::string& unit, const std::string& where) {
  double v = 0;
  const char* end = number.data() + number.size();
  const auto [ptr, ec] = std::from_chars(number.data(), end, v);
  if (number.empty() || ec != std::errc() || ptr != end || !std::isfinite(v) || v < 0)
    throw std::invalid_argument(where + ": time '" + number + "' is not a finite number >= 0");
  const double ps_per = unit == "us" ? 1e6 : unit == "ms" ? 1e9 : unit == "s" ? 1e12 : -1;
  if (ps_per < 0) throw std::invalid_argument(where + ": time unit must be us, ms or s, not '" + unit + "'");
  const double ps = std::round(v * ps_per);
  if (!(ps < 18446744073709551616.0))  // 2^64: sim::Tick's range
    throw std::invalid_argument(where + ": time '" + number + " " + unit +
                                "' is beyond the simulated time's range (about 213 days)");
  return static_cast<sim::Tick>(ps);
}

}  // namespace edflow::davis
