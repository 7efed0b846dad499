#include "power/design_config.h"

#include <nlohmann/json.hpp>

#include "common/param_tree.h"

namespace edflow::power {

DesignConfig design_from(const davis::PlatformConfig& cfg) {
  const auto& ip = cfg.edflow;
  DesignConfig d;
  d.match = ip.abmof.match;
  d.memory.sensor_width = ip.abmof.sensor_width;
  d.memory.sensor_height = ip.abmof.sensor_height;
  d.memory.sfast_sensor_width = ip.sfast.sensor_width;
  d.memory.sfast_sensor_height = ip.sfast.sensor_height;
  d.memory.scales = ip.abmof.scales;
  d.memory.slices = ip.memory.slices;
  d.memory.bits_per_pixel = ip.memory.bits_per_pixel;
  d.memory.pixels_per_word = ip.memory.pixels_per_word;
  d.memory.sfast_copy = ip.memory.sfast_copy;
  d.memory.ports = ip.memory.ports;
  d.search_radius = ip.abmof_timing.radius;
  d.sfast_npc = ip.sfast_timing.npc;
  // The rings StreakRanker/StreakDetector check: outer 12 as built, the
  // thesis's inner 8 as well (§6.3.2).
  d.sfast_ring = ip.sfast.rings == ref::SfastRings::InnerAndOuter ? 12 + 8 : 12;
  d.sad_in_dsp = ip.abmof_timing.sad_in_dsp;
  d.aer_fifo_width = cfg.aer.dvs_fifo_width;
  d.ip_fifo_depth = ip.fifo.ip_input;
  d.dvs_fifo_depth = cfg.aer.dvs_fifo_depth;
  d.usb_fifo_depth = cfg.usb.fifo_depth;
  d.sfast_stream_depth = ip.fifo.sfast_stream;
  d.abmof_input_depth = ip.fifo.abmof_input;
  d.abmof_event_depth = ip.fifo.abmof_event;
  d.output_depth = ip.fifo.output;
  return d;
}

// The --set text of a report value: an array as "3,1,1".
static std::string value_text(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (!v.is_array()) return v.dump();
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + value_text(v[i]);
  return s;
}

davis::PlatformConfig platform_from_effective(const nlohmann::json& effective, const std::vector<std::string>& sets) {
  davis::PlatformConfig cfg;
  ParamTree tree;
  tree.bind(cfg);
  for (auto& [name, entry] : effective.items()) {
    if (!entry.is_object() || !entry.contains("value")) continue;  // e.g. "variant"
    const auto& v = entry["value"];
    tree.set(name, value_text(v), "run configuration");
  }
  for (const auto& s : sets) tree.set_assignment(s, "--set");
  return cfg;
}

}  // namespace edflow::power
