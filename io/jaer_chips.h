// The jAER chips whose AEDAT 2.0 address words EDFLOW-VP knows: sensor size
// and address layout, found from the `# AEChip:` class name.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace edflow::io {

enum class AddressLayout {
  Davis,   // bit 31 APS/IMU, y 30..22, x 21..12, polarity 11, bit 10 special
  Dvs128,  // bit 15 special, y 14..8, x 7..1, bit 0 OFF
};

struct JaerChip {
  const char* short_name;  // "DAVIS346"
  const char* jaer_class;  // what jAER writes after "# AEChip: "
  uint16_t width, height;
  AddressLayout layout;
};

// From a jAER class name or a short name, case-insensitive ("Davis346B",
// "eu.seebetter.ini.chips.davis.Davis346B", "davis346").
std::optional<JaerChip> find_jaer_chip(const std::string& name);
// The chip with this sensor size, for the writer.
std::optional<JaerChip> jaer_chip_for_size(uint16_t width, uint16_t height);
// "DAVIS346, DAVIS240, ..." for messages.
std::string jaer_chip_names();

}  // namespace edflow::io
