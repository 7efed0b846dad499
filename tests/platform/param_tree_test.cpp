// The camera's parameter tree (common/param_tree.h over camera_config.h):
// the one strict parser (issue 18: a value is range-checked before it is
// narrowed; NaN and infinities are refused), one copy of the shared
// rotation parameters (issue 19), where each value was set, the variants as
// TOML files, and the TOML the tree prints reading back to the same tree.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

#include "common/param_tree.h"
#include "platforms/davis346zynq/camera_params.h"

namespace edflow::davis {
namespace {

namespace fs = std::filesystem;

ParamSources sets(std::vector<std::string> a) {
  ParamSources s;
  s.assignments = std::move(a);
  return s;
}
ParamSources variant(const std::string& v, std::vector<std::string> a = {}) {
  ParamSources s = sets(std::move(a));
  s.variant = v;
  return s;
}
ParamSources file(const fs::path& f) {
  ParamSources s;
  s.config_file = f.string();
  return s;
}

struct Camera {
  PlatformConfig cfg;
  ParamTree tree;
  explicit Camera(const ParamSources& src = {}) { configure(cfg, tree, src); }
};

std::string error_of(const ParamSources& src) {
  try {
    Camera c(src);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

fs::path temp_toml(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("edflow_param_tree_" + std::to_string(::getpid()) + name);
  std::ofstream(p) << text;
  return p;
}

TEST(ParamTree, AValueIsRangeCheckedBeforeItIsNarrowed) {
  // 4294968320 = 2^32 + 1024: cast to int first it became 1024 and ran.
  const std::string e = error_of(sets({"edflow.fifo.ip_input=4294968320"}));
  EXPECT_NE(e.find("edflow.fifo.ip_input"), std::string::npos) << e;
  EXPECT_NE(e.find("outside"), std::string::npos) << e;
  EXPECT_NE(error_of(sets({"rotation.slice_events=99999999999999999999"})), "");
  EXPECT_NE(error_of(sets({"aer.dvs_fifo_depth=-4294967296"})), "");
}

TEST(ParamTree, NanAndInfinitiesAreRefused) {
  for (const char* v : {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "1e999"}) {
    const std::string e = error_of(sets({std::string("usb.bandwidth_mbyte_s=") + v}));
    EXPECT_NE(e.find("usb.bandwidth_mbyte_s"), std::string::npos) << v << ": " << e;
  }
  const auto f = temp_toml("nan.toml", "usb.bandwidth_mbyte_s = nan\n");
  const std::string e = error_of(file(f));
  EXPECT_NE(e.find(f.string() + ":1"), std::string::npos) << e;
  fs::remove(f);
  // Param itself refuses NaN too (an assignment in code, not only the parser).
  PlatformConfig cfg;
  EXPECT_THROW(cfg.usb.bandwidth_mbyte_s = std::numeric_limits<double>::quiet_NaN(), std::invalid_argument);
}

// One file may name a parameter once: an array and one of its elements, or
// a quoted dotted key and the same key in its table, are two TOML keys for
// one value, and the later silently won (fuzz_toml_config: "npc[1]" = 13
// after npc = [1, 1, 1] bound 13 to the element the array gave 1).
TEST(ParamTree, AFileThatSetsAParameterTwiceIsRefused) {
  for (const char* text : {"[match]\nnpc = [1, 1, 1]\n\"npc[1]\" = 3\n",
                           "[match]\n\"npc[1]\" = 3\nnpc = [1, 1, 1]\n",
                           "[match]\n\"npc[2]\" = 3\n\"npc[02]\" = 2\n",
                           "\"usb.fifo_depth\" = 64\n[usb]\nfifo_depth = 128\n"}) {
    const auto f = temp_toml("twice.toml", text);
    const std::string e = error_of(file(f));
    EXPECT_NE(e.find("set twice"), std::string::npos) << text << ": " << e;
    EXPECT_NE(e.find(f.string() + ":"), std::string::npos) << e;
    fs::remove(f);
  }
  // Different elements of one array are fine.
  const auto f = temp_toml("elements.toml", "[match]\n\"npc[0]\" = 2\n\"npc[2]\" = 3\n");
  Camera c(file(f));
  EXPECT_EQ(c.tree.effective()["match.npc"]["value"], nlohmann::json::array({2, 1, 3}));  // npc[1] as built
  fs::remove(f);
}

TEST(ParamTree, TheWholeTokenIsTheValue) {
  for (const char* a : {"usb.fifo_depth=12abc", "usb.fifo_depth= 4096", "usb.fifo_depth=4096 ",
                        "usb.fifo_depth=+4096", "usb.fifo_depth=1e3", "usb.fifo_depth=", "usb.fifo_depth=0x",
                        "usb.bandwidth_mbyte_s=40MB", "usb.bandwidth_mbyte_s= 40", "usb.drop_when_full=maybe",
                        "memory.ports=dual"})
    EXPECT_NE(error_of(sets({a})), "") << a;
  Camera c(sets({"usb.fifo_depth=0x2000", "usb.drop_when_full=on", "fuse_stages=no",
                            "usb.throttle_level=010"}));
  EXPECT_EQ(c.cfg.usb.fifo_depth.get(), 8192);
  EXPECT_TRUE(c.cfg.usb.drop_when_full.get());
  EXPECT_FALSE(c.cfg.kernel.fuse_stages.get());
  EXPECT_EQ(c.cfg.usb.throttle_level.get(), 10);  // decimal, not octal
}

TEST(ParamTree, RotationIsOneSetForBothIps) {
  Camera c(sets({"rotation.area_threshold=900"}));
  EXPECT_EQ(c.cfg.edflow.abmof.rotation.area_threshold.get(), 900);
  EXPECT_EQ(c.cfg.edflow.sfast_ip().rotation.area_threshold.get(), 900);
  // The report showed SFAST's copy (false) while ABMOF compared unsigned.
  const auto j = c.tree.effective();
  EXPECT_EQ(j["rotation.unsigned_time_compare"]["value"], true);
  EXPECT_TRUE(c.cfg.edflow.abmof.rotation.unsigned_time_compare.get());
  EXPECT_FALSE(c.cfg.edflow.sfast_ip().rotation.unsigned_time_compare.get());
}

TEST(ParamTree, EachValueSaysWhereItWasSet) {
  const auto f = temp_toml("origin.toml", "# a comment\n[usb]\nfifo_depth = 20000\n");
  ParamSources src = variant("thesis", {"aer.row_cycles=13"});
  src.config_file = f.string();
  src.sensor = "640x480";
  Camera c(src);
  const auto j = c.tree.effective();
  EXPECT_EQ(j["clock_mhz"]["origin"], "default");
  EXPECT_EQ(j["usb.fifo_depth"]["origin"], f.string() + ":3");
  EXPECT_EQ(j["aer.row_cycles"]["origin"], "--set");
  EXPECT_EQ(j["abmof.sensor_width"]["origin"], "--sensor");
  EXPECT_EQ(j["sfast.rings"]["origin"].get<std::string>().rfind("variant thesis (", 0), 0u);
  EXPECT_EQ(j["usb.bandwidth_mbyte_s"]["unit"], "MB/s");
  EXPECT_EQ(j["aer.row_cycles"]["unit"], "cycles");
  EXPECT_EQ(j["aer.dvs_fifo_depth"]["hardware"], "estimated");
  fs::remove(f);
}

TEST(ParamTree, TheThesisVariantIsItsFile) {
  Camera c(variant("thesis"));
  const auto& e = c.cfg.edflow;
  EXPECT_EQ(e.sfast.rings.get(), ref::SfastRings::InnerAndOuter);
  EXPECT_EQ(e.abmof.rotation.area_size_px.get(), 32);
  EXPECT_EQ(e.sfast_ip().rotation.max_duration_us.get(), 100000);
  EXPECT_TRUE(e.abmof.feedback.closed_loop.get());
  EXPECT_EQ(e.abmof.match.npc[0], 2);
  EXPECT_EQ(e.sfast_timing.rw_ii.get(), 6);
  EXPECT_FALSE(e.abmof_timing.reorder.get());
  EXPECT_TRUE(e.abmof_timing.skip_when_half_full.get());
  const std::string err = error_of(variant("jaer"));
  EXPECT_NE(err.find("as-built"), std::string::npos) << err;
  EXPECT_NE(err.find("thesis"), std::string::npos) << err;
}

// The reference keeps its thesis() constructors for unit tests of single
// blocks; the commands apply scenarios/variants/thesis.toml. They must agree.
template <class Cfg>
std::vector<std::string> values(const Cfg& c) {
  ParamTree t;
  Cfg copy = c;
  t.bind(copy);
  std::vector<std::string> out;
  for (auto& [name, e] : t.entries()) out.push_back(name + "=" + e.text());
  return out;
}

TEST(ParamTree, TheThesisFileAgreesWithTheReferenceThesisConfigs) {
  Camera c(variant("thesis"));
  ref::AbmofConfig a = ref::AbmofConfig::thesis();
  a.match.npc.set(0, 2);  // the variant's timing part (§6.4.4), not the reference's
  EXPECT_EQ(values(c.cfg.edflow.abmof), values(a));
  ref::SfastConfig s = ref::SfastConfig::thesis();
  EXPECT_EQ(values(c.cfg.edflow.sfast), values(s));
  EXPECT_EQ(values(c.cfg.edflow.sfast_ip().rotation), values(s.rotation));
}

TEST(ParamTree, TheTomlItPrintsReadsBackToTheSameTree) {
  Camera a(variant("thesis", {"usb.bandwidth_mbyte_s=33.3", "quantum_us=0.1", "rotation.slice_events=987654321",
                            "memory.ports=single", "feedback.d_targ=6.25"}));
  const auto f = temp_toml("round.toml", a.tree.to_toml());
  Camera b(file(f));
  const auto ja = a.tree.effective(), jb = b.tree.effective();
  ASSERT_EQ(ja.size(), jb.size());
  for (auto& [name, e] : ja.items()) EXPECT_EQ(e["value"], jb[name]["value"]) << name;
  fs::remove(f);
}

TEST(ParamTree, AWhatIfOfTheEstimateAloneIsRefusedBySimulatingCommands) {
  const std::string e = error_of(sets({"memory.slices=8"}));
  EXPECT_NE(e.find("memory.slices"), std::string::npos) << e;
  EXPECT_NE(e.find("resource estimate only"), std::string::npos) << e;
  ParamSources priced = sets({"memory.slices=8", "abmof.timing.radius=2"});
  priced.simulated = false;
  Camera c(priced);
  EXPECT_EQ(c.cfg.edflow.memory.slices.get(), 8);
}

}  // namespace
}  // namespace edflow::davis
