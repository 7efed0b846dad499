#include "io/jaer_chips.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace edflow::io {

namespace {

// The DAVIS family shares one address layout (jAER DavisChip); sizes from
// the chips' data sheets. For 128x128 the writer picks the DVS128.
constexpr std::array<JaerChip, 5> kChips{{
    {"DAVIS346", "eu.seebetter.ini.chips.davis.Davis346B", 346, 260, AddressLayout::Davis},
    {"DAVIS240", "eu.seebetter.ini.chips.davis.DAVIS240C", 240, 180, AddressLayout::Davis},
    {"DAVIS640", "eu.seebetter.ini.chips.davis.Davis640", 640, 480, AddressLayout::Davis},
    {"DVS128", "ch.unizh.ini.jaer.chip.retina.DVS128", 128, 128, AddressLayout::Dvs128},
    {"DAVIS128", "eu.seebetter.ini.chips.davis.Davis128", 128, 128, AddressLayout::Davis},
}};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

std::optional<JaerChip> find_jaer_chip(const std::string& name) {
  std::string n = lower(name);
  // The class's last component carries the model ("Davis346B", "DAVIS240C").
  auto dot = n.rfind('.');
  std::string model = dot == std::string::npos ? n : n.substr(dot + 1);
  for (const auto& c : kChips)
    if (model.find(lower(c.short_name)) != std::string::npos) return c;
  return std::nullopt;
}

std::optional<JaerChip> jaer_chip_for_size(uint16_t width, uint16_t height) {
  for (const auto& c : kChips)
    if (c.width == width && c.height == height) return c;
  return std::nullopt;
}

std::string jaer_chip_names() {
  std::string out;
  for (const auto& c : kChips) out += (out.empty() ? "" : ", ") + std::string(c.short_name);
  return out;
}

}  // namespace edflow::io
