// What a FIFO configuration of `edflow-vp fifo-size` saves by the resource
// model (power/resources.h): BRAM18K, LUT and FF of Table 6.5's total (the
// AER block and the IPs, the HLS streams included, power/stream_fifos.h)
// and, apart, of the USB FIFO's row `usb.fifo`, which that total leaves out.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace edflow::app {

// The model's figures for the run configuration `config` (a report's
// "config") with these "--set name=value" depths:
// {"total": {"bram18k", "lut", "ff"}, "usb_fifo": {...}}, or the model's
// reason for rejecting them (a depth below its range) as a string.
nlohmann::json priced(const nlohmann::json& config, const std::vector<std::string>& sets);

// as built - with, per part and figure ({"total": {"bram18k", "lut", "ff"},
// "usb_fifo": {...}}), or the reason there is no figure (a string).
nlohmann::json saved(const nlohmann::json& as_built, const nlohmann::json& with);

// A FIFO row's fields from saved(): bram18k_saved, lut_saved, ff_saved
// (the total's) and usb_fifo {bram18k_saved, lut_saved, ff_saved}; a reason
// in each of them if there is no figure; null in each if `modelled` is false.
void add_savings(nlohmann::json& row, const nlohmann::json& saving, bool modelled);

}  // namespace edflow::app
