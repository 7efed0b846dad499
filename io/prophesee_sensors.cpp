#include "io/prophesee_sensors.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace edflow::io {

namespace {

struct KnownSensor {
  const char* key;  // found in the plugin name, or equal to the generation
  uint32_t width, height;
};

// Prophesee's sensor generations and their arrays (Prophesee product
// pages): Gen3.1 VGA 640x480, Gen4.1 HD and Sony IMX636 1280x720, GenX320
// 320x320. Longer keys first, so "gen41" is not read as "gen4".
constexpr std::array<KnownSensor, 7> kSensors{{
    {"genx320", 320, 320},
    {"imx636", 1280, 720},
    {"gen41", 1280, 720},
    {"gen31", 640, 480},
    {"4.1", 1280, 720},
    {"3.1", 640, 480},
    {"320", 320, 320},
}};

}  // namespace

std::optional<std::pair<uint32_t, uint32_t>> prophesee_sensor_size(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  n.erase(0, n.find_first_not_of(' '));
  n.erase(n.find_last_not_of(' ') + 1);
  for (const auto& s : kSensors) {
    const std::string key = s.key;
    const bool generation = key.find('.') != std::string::npos || key == "320";
    if (generation ? n == key : n.find(key) != std::string::npos) return std::pair{s.width, s.height};
  }
  return std::nullopt;
}

}  // namespace edflow::io
