// The register map is one description: docs/register_map.md and the
// firmware's edflow_regs.h must be what the tables generate, and the
// tables must hold the as-built offsets (DESIGN.md "Registers", the HLS
// driver headers). EDFLOW_UPDATE_GENERATED=1 rewrites the two files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "firmware/edflow_regs.h"
#include "platforms/davis346zynq/register_map.h"

using namespace edflow;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void check_generated(const std::string& rel, const std::string& text) {
  const std::string path = std::string(EDFLOW_SOURCE_DIR) + "/" + rel;
  if (std::getenv("EDFLOW_UPDATE_GENERATED")) std::ofstream(path) << text;
  EXPECT_EQ(slurp(path), text) << rel << " differs from the register tables; regenerate with "
                                          "EDFLOW_UPDATE_GENERATED=1";
}

uint64_t addr(const bus::BlockSpec& b, const char* reg) {
  auto* r = b.find(reg);
  EXPECT_NE(r, nullptr) << b.name << "." << reg;
  return r ? b.base + r->offset : 0;
}

}  // namespace

TEST(RegisterMap, DocsAndFirmwareHeaderAreGenerated) {
  check_generated("docs/register_map.md", davis::register_map_markdown());
  check_generated("firmware/edflow_regs.h", davis::register_map_c_header());
}

TEST(RegisterMap, TablesAreConsistent) {
  for (auto* b : davis::register_map()) EXPECT_NO_THROW(bus::check_block_spec(*b)) << b->name;
  auto all = davis::register_map();
  for (size_t i = 1; i < all.size(); ++i)
    EXPECT_GE(all[i]->base, all[i - 1]->base + all[i - 1]->size) << "windows overlap";
}

TEST(RegisterMap, AsBuiltOffsets) {
  // Block design address segments and HLS driver headers.
  EXPECT_EQ(davis::sfast_block().base, 0x43C50000u);
  EXPECT_EQ(davis::abmof_block().base, 0x43C60000u);
  EXPECT_EQ(davis::event_mux_block().base, 0x43C30000u);
  EXPECT_EQ(davis::stream_switch_block().base, 0x43C20000u);
  EXPECT_EQ(davis::stream_duplicate_block().base, 0x43C40000u);
  EXPECT_EQ(davis::events_generator_block().base, 0x43C10000u);
  EXPECT_EQ(addr(davis::sfast_block(), "config"), 0x43C50010u);
  EXPECT_EQ(addr(davis::sfast_block(), "events_in_lo"), 0x43C50018u);
  EXPECT_EQ(addr(davis::sfast_block(), "events_out_lo"), 0x43C50024u);
  EXPECT_EQ(addr(davis::sfast_block(), "corners_lo"), 0x43C50030u);
  EXPECT_EQ(addr(davis::sfast_block(), "threshold"), 0x43C5003Cu);
  EXPECT_EQ(addr(davis::sfast_block(), "area_threshold"), 0x43C50044u);
  for (const char* r : {"delta_ts", "area_threshold", "feedback_threshold", "vector_count",
                        "radius_sum", "average_target"}) {
    // Every ABMOF status value has its clear-on-read flag at +4.
    const std::string vld = std::string(r) + "_vld";
    EXPECT_EQ(addr(davis::abmof_block(), vld.c_str()), addr(davis::abmof_block(), r) + 4) << r;
    EXPECT_EQ(davis::abmof_block().find(vld)->access, bus::Access::ROC);
  }
  EXPECT_EQ(addr(davis::abmof_block(), "delta_ts"), 0x43C60018u);
  EXPECT_EQ(addr(davis::abmof_block(), "average_target"), 0x43C60040u);
}

TEST(RegisterMap, FirmwareHeaderMatchesTables) {
  // Compiled here as C++, the firmware's macros must equal the tables.
  EXPECT_EQ(EDFLOW_SFAST_CONFIG, addr(davis::sfast_block(), "config"));
  EXPECT_EQ(EDFLOW_SFAST_THRESHOLD_VLD, addr(davis::sfast_block(), "threshold_vld"));
  EXPECT_EQ(EDFLOW_ABMOF_FEEDBACK_THRESHOLD, addr(davis::abmof_block(), "feedback_threshold"));
  EXPECT_EQ(EDFLOW_STREAM_SWITCH_CONFIG, addr(davis::stream_switch_block(), "config"));
  EXPECT_EQ(EDFLOW_EVENTS_GENERATOR_EVENT_VLD, addr(davis::events_generator_block(), "event_vld"));
}

// The IPs' descriptions are built from their configuration: a reset value
// that shows a parameter is that parameter's value; the as-built header
// holds the defaults.
TEST(RegisterMap, ResetValuesFollowTheirParameters) {
  ref::SfastConfig s;
  s.threshold = 6;
  s.rotation.area_threshold = 1200;
  const bus::BlockSpec sb = davis::sfast_block(s);
  EXPECT_EQ(sb.at("threshold").reset, 6u);
  EXPECT_EQ(sb.at("area_threshold").reset, 1200u);
  EXPECT_STREQ(sb.at("threshold").reset_from, "sfast.threshold");
  ref::AbmofConfig a;
  a.rotation.area_threshold = 900;
  a.feedback.k_init = 800;
  a.feedback.target = 44;
  const bus::BlockSpec ab = davis::abmof_block(a);
  EXPECT_EQ(ab.reset_of("area_threshold"), 900u);
  EXPECT_EQ(ab.reset_of("feedback_threshold"), 800u);
  EXPECT_EQ(ab.reset_of("average_target"), 44u);
  EXPECT_EQ(EDFLOW_SFAST_THRESHOLD_RESET, 3u);
  EXPECT_EQ(EDFLOW_ABMOF_AVERAGE_TARGET_RESET, davis::abmof_block().reset_of("average_target"));
  // A status value of 64 bits: its low and high words and its valid flag.
  const auto v = davis::sfast_block().status_values();
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[0].name, "events_in");
  EXPECT_STREQ(v[0].hi->name, "events_in_hi");
  EXPECT_EQ(v[3].hi, nullptr);
}
