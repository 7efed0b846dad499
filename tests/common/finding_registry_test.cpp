// One findings registry (common/finding_registry.cpp): docs/findings.md is
// what it generates, every code a producer names is declared there (a scan
// of the sources: producers name their code through finding_info, or the
// reference's Quirk table), no producer writes a code of its own, and every
// declared code has a producer. EDFLOW_UPDATE_GENERATED=1 rewrites the doc.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "common/finding_registry.h"
#include "reference/finding_log.h"

using namespace edflow;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The tool's sources (not its tests: they may build findings of their own).
std::vector<fs::path> sources() {
  std::vector<fs::path> v;
  for (const char* dir : {"common", "io", "reference", "sim", "models", "power", "platforms", "apps",
                          "metrics", "synth", "firmware"})
    for (auto& e : fs::recursive_directory_iterator(fs::path(EDFLOW_SOURCE_DIR) / dir))
      if (e.path().extension() == ".cpp" || e.path().extension() == ".h") v.push_back(e.path());
  return v;
}

}  // namespace

TEST(FindingRegistry, DocIsGenerated) {
  const std::string path = std::string(EDFLOW_SOURCE_DIR) + "/docs/findings.md";
  if (std::getenv("EDFLOW_UPDATE_GENERATED")) std::ofstream(path) << findings_markdown();
  EXPECT_EQ(slurp(path), findings_markdown()) << "docs/findings.md differs from the registry; regenerate "
                                                 "with EDFLOW_UPDATE_GENERATED=1";
}

TEST(FindingRegistry, CodesAreUniqueAndEveryQuirkIsDeclared) {
  std::set<std::string> codes;
  for (const FindingInfo& f : finding_registry()) EXPECT_TRUE(codes.insert(f.code).second) << f.code;
  for (size_t q = 0; q < static_cast<size_t>(ref::Quirk::kCount); ++q)
    EXPECT_NO_THROW(ref::quirk_info(static_cast<ref::Quirk>(q))) << "quirk " << q;
  EXPECT_THROW(finding_info("no.such_finding"), std::logic_error);
}

TEST(FindingRegistry, EveryProducedCodeIsDeclaredAndEveryDeclaredCodeProduced) {
  const std::regex named(R"re(finding_info\("([a-z0-9_.]+)"\))re");
  // A code written straight into a finding, not through the registry.
  const std::regex own(R"re((\.code\s*=\s*"|\{"code",\s*"|findings_?\(\{"))re");
  std::set<std::string> produced;
  const std::string quirks = slurp(fs::path(EDFLOW_SOURCE_DIR) / "reference/finding_log.cpp");
  for (size_t q = 0; q < static_cast<size_t>(ref::Quirk::kCount); ++q)
    produced.insert(ref::quirk_info(static_cast<ref::Quirk>(q)).code);
  for (const fs::path& p : sources()) {
    if (p.filename() == "finding_registry.cpp") continue;
    const std::string text = slurp(p);
    for (std::sregex_iterator m(text.begin(), text.end(), named), end; m != end; ++m) {
      EXPECT_NO_THROW(finding_info((*m)[1].str())) << p;
      produced.insert((*m)[1].str());
    }
    EXPECT_FALSE(std::regex_search(text, own)) << p << " writes a finding code of its own";
  }
  for (const FindingInfo& f : finding_registry())
    EXPECT_TRUE(produced.count(f.code)) << f.code << " is declared but no producer emits it";
}

// A finding's message text is its registry entry's: a producer passes only
// the values (finding_message), it builds no sentence of its own.
TEST(FindingRegistry, ProducersPassValuesNotText) {
  // A statement that names a finding and formats or concatenates text.
  const std::regex statement(R"re(finding_info\("[a-z0-9_.]+"\)[^;]*;)re");
  const std::regex text(R"re(fmt::format\(|std::to_string\(|"\s*\+)re");
  const std::regex message_literal(R"re(\.message\s*=\s*")re");
  for (const fs::path& p : sources()) {
    if (p.filename() == "finding_registry.cpp") continue;
    const std::string src = slurp(p);
    for (std::sregex_iterator m(src.begin(), src.end(), statement), end; m != end; ++m)
      EXPECT_FALSE(std::regex_search(m->str(), text)) << p << " builds a finding's text: " << m->str();
    EXPECT_FALSE(std::regex_search(src, message_literal)) << p << " writes a finding's message";
  }
}

// The messages the reports held when the producers built them.
TEST(FindingRegistry, MessagesFillTheirTemplates) {
  EXPECT_EQ(finding_message("usb.packet_exceeds_usb2_bulk_max", fmt::arg("bytes", 1024), fmt::arg("usb2_max", 512),
                            fmt::arg("as_built_max", 1024)),
            "bulk IN packet of 1024 bytes: USB 2.0 high speed allows at most 512 bytes per bulk packet (as built "
            "the limit is 1024)");
  EXPECT_EQ(finding_message("power.exceeds_device", fmt::arg("needed", 120000.4), fmt::arg("resource", "lut"),
                            fmt::arg("device", "xc7z100-1"), fmt::arg("available", 277400.0),
                            fmt::arg("percent", 43.26)),
            "the modelled IPs need 120000 lut but the xc7z100-1 has 277400 (43 %): the design does not fit");
  EXPECT_EQ(finding_message("platform.sensor_larger_than_ip", fmt::arg("width", 640), fmt::arg("height", 480),
                            fmt::arg("ip_width", 346), fmt::arg("ip_height", 260)),
            "the input is 640x480 but the EDFLOW IPs are built for 346x260: events beyond that get no corner or "
            "flow; --sensor 640x480 rebuilds the IPs for it");
  // An entry without a template says its summary; missing values are a producer bug.
  EXPECT_EQ(finding_message("abmof.valid_count_9bit_wrap"), finding_info("abmof.valid_count_9bit_wrap").summary);
  EXPECT_THROW(finding_message("power.exceeds_device", fmt::arg("needed", 1.0)), std::logic_error);
}
