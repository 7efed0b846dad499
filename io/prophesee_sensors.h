// The sensor size of a Prophesee recording whose header names its camera
// but not its size: Metavision writes `% plugin_name hal_plugin_gen41_evk3`
// or `% sensor_generation 4.1` into EVT 2.0/3.0 headers, and older files
// carry `% format EVT3` without width and height.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace edflow::io {

// {width, height} for a plugin name or a sensor generation ("gen31",
// "hal_plugin_imx636_evk4", "4.1"); nullopt when the name says nothing
// known. Case-insensitive.
std::optional<std::pair<uint32_t, uint32_t>> prophesee_sensor_size(const std::string& name);

}  // namespace edflow::io
