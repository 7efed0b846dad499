// Profiles: the shipped ones load and are calibrated; a missing, negative,
// non-numeric or unknown entry is rejected with the entry's name.
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "power/calibrate.h"
#include "power/profile.h"

using namespace edflow::power;

namespace {

std::string shipped(const char* name) {
  std::ifstream f(std::string(EDFLOW_SOURCE_DIR) + "/power/profiles/" + name + ".toml");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string error_of(const std::string& text) {
  try {
    parse_profile(text, "edited.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Profile, ShippedProfilesLoad) {
  const auto fpga = load_profile(profile_path("xc7z100-1"));
  EXPECT_EQ(fpga.name, "xc7z100-1");
  EXPECT_DOUBLE_EQ(fpga.energy_pj[static_cast<size_t>(Action::BramRead)], 12.0);
  EXPECT_DOUBLE_EQ(fpga.ps7_w, 1.53);
  const auto asic = load_profile(profile_path("asic-28nm"));
  EXPECT_EQ(asic.name, "asic-28nm");
  EXPECT_DOUBLE_EQ(asic.ps7_w, 0.0);
}

TEST(Profile, MissingEntryIsNamed) {
  const auto text = std::regex_replace(shipped("xc7z100-1"), std::regex("\nsad_dsp = [^\n]*"), "");
  EXPECT_NE(error_of(text).find("energy_pj.sad_dsp is missing"), std::string::npos) << error_of(text);
}

TEST(Profile, NegativeEntryIsNamed) {
  const auto text =
      std::regex_replace(shipped("xc7z100-1"), std::regex("\nff = 0.04"), "\nff = -0.04");
  EXPECT_NE(error_of(text).find("idle_uw_per_mhz.ff is negative"), std::string::npos)
      << error_of(text);
}

TEST(Profile, UnknownOrNonNumericEntryIsNamed) {
  const auto unknown = shipped("xc7z100-1") + "\n[energy_pj2]\nfoo = 1.0\n";
  EXPECT_NE(error_of(unknown).find("energy_pj2.foo is not a known entry"), std::string::npos)
      << error_of(unknown);
  const auto text = std::regex_replace(shipped("xc7z100-1"), std::regex("\nps7 = 1.53"),
                                       "\nps7 = \"a lot\"");
  EXPECT_NE(error_of(text).find("fixed_dynamic_w.ps7 is not a number"), std::string::npos)
      << error_of(text);
  EXPECT_NE(error_of("[profile\n").find("edited.toml"), std::string::npos);
}

TEST(Profile, ShippedCalibrationIsTheFitAndEveryFactorIsPlausible) {
  const auto p = load_profile(profile_path("xc7z100-1"));
  const auto fit = fit_calibration(p, DesignConfig{}, 100.0);
  EXPECT_TRUE(fit.all_in_range) << "furthest from 1: " << fit.worst;
  const auto& c = p.calibration;
  const auto& f = fit.factors;
  for (auto [shipped_v, fitted] :
       {std::pair{c.activity, f.activity}, {c.idle, f.idle}, {c.fixed, f.fixed},
        {c.lut_abmof, f.lut_abmof}, {c.ff_abmof, f.ff_abmof}, {c.lut_sfast, f.lut_sfast},
        {c.ff_sfast, f.ff_sfast}}) {
    EXPECT_NEAR(shipped_v, fitted, 1e-3);  // re-run `edflow-vp resources --calibrate` if this fails
    EXPECT_GE(shipped_v, 0.5);
    EXPECT_LE(shipped_v, 2.0);
  }
}

TEST(Profile, DeviceCapacityIsAnEntryToo) {
  const auto fpga = load_profile(profile_path("xc7z100-1"));
  EXPECT_DOUBLE_EQ(fpga.device.bram18k, 1510);  // 755 RAMB36 (DS190)
  EXPECT_DOUBLE_EQ(fpga.device.dsp, 2020);
  EXPECT_DOUBLE_EQ(load_profile(profile_path("asic-28nm")).device.bram18k, 0);  // no limit
  const auto text = std::regex_replace(shipped("xc7z100-1"), std::regex("\nbram18k = 1510"), "");
  EXPECT_NE(error_of(text).find("device.bram18k is missing"), std::string::npos) << error_of(text);
}
