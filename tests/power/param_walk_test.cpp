// Every declared parameter against its hardware flag (common/param.h, Hw):
// set to each of a few other legal values, the resource and power estimate
// (power/design_config.h: resources, power at the busy and quiet operating
// points, EFAST's timestamp surface) must move for some value exactly when
// the declaration says the parameter changes the priced hardware
// (estimated, estimate_only), and never move for the others (no,
// unmodelled). A new parameter is walked the day it is declared.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/param_tree.h"
#include "platforms/davis346zynq/camera_config.h"
#include "power/design_config.h"
#include "power/estimator.h"
#include "power/operating_point.h"

namespace edflow::power {
namespace {

using nlohmann::json;

json estimate(const davis::PlatformConfig& cfg) {
  static const TechProfile profile = load_profile(profile_path("xc7z100-1"));
  const DesignConfig d = design_from(cfg);
  const auto res = estimate_resources(d, profile.calibration);
  const double mhz = cfg.kernel.clock_mhz;
  const auto sae = memory::efast_sae_array(cfg.edflow.efast_sae);
  return {{"resources", res.to_json()},
          {"busy", estimate_power(profile, res, operating_activity(d, busy_point()), mhz).to_json()},
          {"quiet", estimate_power(profile, res, operating_activity(d, quiet_point()), mhz).to_json()},
          {"efast_sae", {sae.banks(), sae.bank_depth(), sae.word_bits(), sae.bram18k()}}};
}

// Other values worth trying, as the parser reads them: for numbers twice,
// half, a step either way and the range's ends.
std::vector<std::string> others(const ParamTree::Entry& e, const json& d) {
  std::vector<std::string> out;
  const json lo = e.range[0], hi = e.range[1];
  if (e.type == "bool") return {d.get<bool>() ? "false" : "true"};
  if (e.type == "enum") {
    for (auto& c : e.choices)
      if (c != d.get<std::string>()) out.push_back(c);
    return out;
  }
  if (e.type == "string") return {d.get<std::string>().empty() ? "top.edflow.*" : ""};
  if (e.type == "real") {
    const double v = d.get<double>();
    for (double c : {v * 2, v * 1.5, v / 2, lo.get<double>(), hi.get<double>()})
      if (c != v && c >= lo.get<double>() && c <= hi.get<double>()) out.push_back(json(c).dump());
    return out;
  }
  const int64_t v = d.get<int64_t>();
  for (int64_t c : {v * 2, v + 2, v + 1, v - 1, v / 2, lo.get<int64_t>(), hi.get<int64_t>()})
    if (c != v && c >= lo.get<int64_t>() && c <= hi.get<int64_t>()) out.push_back(std::to_string(c));
  return out;
}

// Where the defaults hide a priced parameter's effect, the walk starts
// from a design that shows it: the BRAM mapping gives 512-deep RAMs their
// 512x36 aspect only in simple dual port, and EFAST's surface is 4086 deep.
const std::map<std::string, std::vector<std::string>> kContext = {
    {"efast.sae.ports", {"efast.sensor_width=32", "efast.sensor_height=32", "efast.sae.row_words=32"}}};

void in_context(davis::PlatformConfig& cfg, ParamTree& tree, const std::string& name) {
  tree.bind(cfg);
  if (auto it = kContext.find(name); it != kContext.end())
    for (const auto& a : it->second) tree.set_assignment(a, "walk context");
}

// What the walk sets: each scalar by its name, each element of an array
// (one per scale) as name[i], from that element's default.
struct Walked {
  std::string name;
  const ParamTree::Entry* entry;
  json default_value;
};
std::vector<Walked> walked(const ParamTree& listing) {
  std::vector<Walked> out;
  for (const auto& [name, entry] : listing.entries()) {
    if (entry.length == 0) out.push_back({name, &entry, entry.default_value});
    for (size_t i = 0; i < entry.length; ++i)
      out.push_back({name + "[" + std::to_string(i) + "]", &entry, entry.default_value[i]});
  }
  return out;
}

TEST(ParamWalk, ArrayElementsAreWalkedOneByOne) {
  davis::PlatformConfig names;
  ParamTree listing;
  listing.bind(names);
  std::set<std::string> w;
  for (const auto& x : walked(listing)) w.insert(x.name);
  for (const char* n : {"match.npc[0]", "match.npc[1]", "match.npc[2]", "match.block[2]",
                        "abmof.timing.reorder_overhead[1]"})
    EXPECT_EQ(w.count(n), 1u) << n;
  EXPECT_EQ(w.count("abmof.timing.reorder_overhead[2]"), 0u);  // scale 2 has no reOrderStream
}

TEST(ParamWalk, TheEstimateMovesExactlyForTheHardwareParameters) {
  davis::PlatformConfig names;
  ParamTree listing;
  listing.bind(names);
  ASSERT_GT(listing.entries().size(), 100u);
  for (const auto& [name, entry_ptr, default_value] : walked(listing)) {
    const ParamTree::Entry& entry = *entry_ptr;
    const bool priced = entry.hardware == Hw::estimated || entry.hardware == Hw::estimate_only;
    int legal = 0;
    std::string moved_by;
    davis::PlatformConfig base_cfg;
    ParamTree base_tree;
    in_context(base_cfg, base_tree, name);
    const json base = estimate(base_cfg);
    for (const auto& text : others(entry, default_value)) {
      davis::PlatformConfig cfg;
      ParamTree tree;
      in_context(cfg, tree, name);
      try {
        tree.set(name, text, "walk");
        cfg.validate();
      } catch (const std::invalid_argument&) {
        continue;  // not legal with the other defaults (a rule across parameters)
      }
      ++legal;
      if (estimate(cfg) != base && moved_by.empty()) moved_by = text;
    }
    EXPECT_GT(legal, 0) << name << ": no second legal value to walk";
    if (priced) EXPECT_FALSE(moved_by.empty()) << name << " is declared " << hw_name(entry.hardware)
                                               << " but no value moves the estimate";
    else EXPECT_TRUE(moved_by.empty()) << name << " is declared " << hw_name(entry.hardware)
                                       << " but " << name << "=" << moved_by << " moves the estimate";
  }
}

// The bug of issue 19: NPC at scales 1 and 2 never reached the resources.
TEST(ParamWalk, NpcAtEveryScaleChangesTheDsps) {
  for (const char* name : {"match.npc[0]", "match.npc[1]", "match.npc[2]"}) {
    davis::PlatformConfig cfg;
    ParamTree tree;
    tree.bind(cfg);
    const auto before = estimate_resources(design_from(cfg), Calibration{}).at("abmof").dsp;
    tree.set(name, "3", "test");
    if (std::string(name) == "match.npc[0]") tree.set(name, "5", "test");
    const auto after = estimate_resources(design_from(cfg), Calibration{}).at("abmof").dsp;
    EXPECT_GT(after, before) << name;
  }
}

}  // namespace
}  // namespace edflow::power
