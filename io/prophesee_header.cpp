#include "io/prophesee_header.h"
#include "io/prophesee_sensors.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <tuple>

namespace edflow::io {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The number after key= in "EVT3;height=720;width=1280", or 0.
uint32_t keyed(const std::string& s, const std::string& key) {
  auto at = s.find(key + "=");
  return at == std::string::npos
             ? 0
             : static_cast<uint32_t>(std::strtoul(s.c_str() + at + key.size() + 1, nullptr, 10));
}

void parse_line(const std::string& raw, PropheseeHeader& h) {
  std::string l = lower(raw);
  if (l.starts_with("% geometry ")) {
    unsigned w = 0, hh = 0;
    if (std::sscanf(l.c_str() + 11, "%ux%u", &w, &hh) == 2) h.width = w, h.height = hh;
  } else if (l.starts_with("% format ")) {
    if (l.find("evt3") != std::string::npos)
      h.encoding = "evt3";
    else if (l.find("evt2") != std::string::npos)
      h.encoding = "evt2";
    if (uint32_t w = keyed(l, "width")) h.width = w;
    if (uint32_t hh = keyed(l, "height")) h.height = hh;
  } else if (l.starts_with("% evt ")) {
    if (l.find("3.0") != std::string::npos)
      h.encoding = "evt3";
    else if (l.find("2.0") != std::string::npos)
      h.encoding = "evt2";
  } else if (l.starts_with("% width ")) {
    h.width = static_cast<uint32_t>(std::strtoul(l.c_str() + 8, nullptr, 10));
  } else if (l.starts_with("% height ")) {
    h.height = static_cast<uint32_t>(std::strtoul(l.c_str() + 9, nullptr, 10));
  } else if (l.starts_with("% version ")) {
    h.dat_version = std::atoi(l.c_str() + 10);
  } else if (l.starts_with("% data file containing")) {
    h.encoding = "dat";
  } else if (l.starts_with("% plugin_name ") || l.starts_with("% sensor_generation ")) {
    h.sensor_name = raw.substr(raw.find(' ', 2) + 1);
  }
}

}  // namespace

PropheseeHeader read_prophesee_header(ByteSource& src) {
  PropheseeHeader h;
  std::string line;
  for (int lines = 0;; ++lines) {
    if (!src.next_is_text_line('%')) break;
    if (lines > 10000) src.fail(src.offset(), "header has more than 10000 lines");
    src.read_line(line, 4096);
    if (line == "% end") break;
    parse_line(line, h);
  }
  // A size the header states wins over the one its camera's name implies.
  if (h.width == 0 && h.height == 0 && !h.sensor_name.empty())
    if (auto size = prophesee_sensor_size(h.sensor_name)) std::tie(h.width, h.height) = *size;
  return h;
}

}  // namespace edflow::io
