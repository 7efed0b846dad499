// The SFAST/ABMOF register files over the TimedRegisters: a status value
// and its valid flag at +4 (+8 after a 64-bit value), cleared on read; a
// config write reaches the TimedRegister at its access time.
#include <gtest/gtest.h>

#include "platforms/davis346zynq/register_map.h"
#include "platforms/davis346zynq/edflow/abmof_register_file.h"
#include "platforms/davis346zynq/edflow/sfast_register_file.h"
#include "platforms/davis346zynq/timed_register_binding.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;

namespace {

uint32_t rd(bus::RegisterFile& rf, uint32_t off, sim::Tick t) {
  uint32_t v = 0;
  EXPECT_EQ(rf.access(false, off, &v, t), tlm::TLM_OK_RESPONSE);
  return v;
}

json scenario() {
  sim::ClockDomain clk(100.0);
  pe::SfastRegisters s{davis::sfast_block()};
  pe::AbmofRegisters a{davis::abmof_block()};
  davis::SfastRegisterFile srf("sfast_regs", s, clk);
  davis::AbmofRegisterFile arf("abmof_regs", a, clk);
  // The PS reads the status registers, a PE the config (history is kept
  // for a bound reader only).
  sim::LocalClock ps("ps"), pe("pe");
  davis::bind_ps_reader(s.threshold, ps);
  davis::bind_ps_reader(s.corners, ps);
  davis::bind_ps_reader(a.feedback_threshold, ps);
  davis::bind_ps_reader(a.config, pe);
  json j;
  j["thr_reset"] = rd(srf, 0x3C, 10);
  j["thr_vld0"] = rd(srf, 0x40, 10);  // nothing changed yet
  s.threshold.write(5, 100);
  j["thr_vld_before"] = rd(srf, 0x40, 50);  // the change is at 100
  j["thr_vld1"] = rd(srf, 0x40, 200);
  j["thr_vld2"] = rd(srf, 0x40, 300);  // cleared by the read before
  j["thr"] = rd(srf, 0x3C, 300);
  s.corners.write(0x1'0000'0002ull, 400);  // 64-bit: lo, hi, flag at +8
  j["corners_lo"] = rd(srf, 0x30, 500);
  j["corners_hi"] = rd(srf, 0x34, 500);
  j["corners_vld"] = rd(srf, 0x38, 500);
  a.feedback_threshold.write(733, 600);
  j["fb"] = rd(arf, 0x28, 700);
  j["fb_vld"] = rd(arf, 0x2C, 700);
  j["fb_vld_again"] = rd(arf, 0x2C, 800);
  uint32_t cfg = (1000u << 8) | 1u;
  arf.access(true, 0x10, &cfg, 900);
  j["cfg_before"] = a.config.read(850);
  j["cfg_after"] = a.config.read(1000);
  j["cfg_readback"] = rd(arf, 0x10, 1000);
  uint32_t junk = 7;
  arf.access(true, 0x20, &junk, 1100);  // status is read only
  j["area_after_write"] = rd(arf, 0x20, 1200);
  return j;
}

}  // namespace

TEST(StatusRegisters, ValidFlagsAndTimedConfig) {
  auto r = test::run_isolated(scenario, 60);
  ASSERT_TRUE(r.ok) << r.error;
  const json& j = r.value;
  EXPECT_EQ(j["thr_reset"], 3);
  EXPECT_EQ(j["thr_vld0"], 0);
  EXPECT_EQ(j["thr_vld_before"], 0) << "a read before the change's time does not see it";
  EXPECT_EQ(j["thr_vld1"], 1);
  EXPECT_EQ(j["thr_vld2"], 0) << "clear on read";
  EXPECT_EQ(j["thr"], 5);
  EXPECT_EQ(j["corners_lo"], 2);
  EXPECT_EQ(j["corners_hi"], 1);
  EXPECT_EQ(j["corners_vld"], 1);
  EXPECT_EQ(j["fb"], 733);
  EXPECT_EQ(j["fb_vld"], 1);
  EXPECT_EQ(j["fb_vld_again"], 0);
  EXPECT_EQ(j["cfg_readback"], (1000u << 8) | 1u);
  EXPECT_EQ(j["cfg_before"], 0) << "the PE sees the write only from its time on";
  EXPECT_EQ(j["cfg_after"], (1000u << 8) | 1u);
  EXPECT_EQ(j["area_after_write"], 700) << "writes to status registers are ignored";
}
