// A configuration write's three times (bus::RegisterWriteLog): issued by
// the initiator, accepted by the AXI4-Lite slave, first used by the PE
// that reads it for an item; a write overwritten before any read has no
// first use; a read before the write's time is not its use.
#include <gtest/gtest.h>

#include "models/bus/register_write_log.h"
#include "platforms/davis346zynq/edflow/abmof_register_file.h"
#include "platforms/davis346zynq/register_map.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;

namespace {

json scenario() {
  sim::ClockDomain clk(100.0);
  pe::AbmofRegisters a{davis::abmof_block()};
  davis::AbmofRegisterFile arf("abmof_regs", a, clk);
  sim::LocalClock pe("pe");
  a.config.bind_reader(pe);
  bus::RegisterWriteLog log;
  log.watch(arf, a.config, "top.pe");
  a.config.read(100, 1);  // the reset value: no write used
  uint32_t v = 0x101;
  arf.access(true, 0x10, &v, 1000, 0xF, 800);  // issued at 800, accepted at 1000
  a.config.read(900, 2);   // before the write: not its use
  a.config.read(1500, 3);  // the first item after it
  a.config.read(1600, 4);  // already used
  v = 0x201;
  arf.access(true, 0x10, &v, 2000, 0xF, 1900);  // overwritten before any read
  v = 0x301;
  arf.access(true, 0x10, &v, 2100);  // a direct write: issued as accepted
  a.config.read(2500, 5);
  return log.json();
}

}  // namespace

TEST(RegisterWriteLog, IssuedAcceptedFirstUsed) {
  auto r = test::run_isolated(scenario, 60);
  ASSERT_TRUE(r.ok) << r.error;
  const json& w = r.value;
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0]["register"], "abmof.config");
  EXPECT_EQ(w[0]["write"], 1);
  EXPECT_EQ(w[0]["value"], 0x101);
  EXPECT_DOUBLE_EQ(w[0]["issued_us"].get<double>(), 800e-6);
  EXPECT_DOUBLE_EQ(w[0]["accepted_us"].get<double>(), 1000e-6);
  EXPECT_DOUBLE_EQ(w[0]["first_used_us"].get<double>(), 1500e-6);
  EXPECT_EQ(w[0]["event"], 3);
  EXPECT_EQ(w[0]["pe"], "top.pe");
  EXPECT_TRUE(w[1]["first_used_us"].is_null()) << "overwritten before an item read it";
  EXPECT_TRUE(w[1]["event"].is_null());
  EXPECT_DOUBLE_EQ(w[2]["issued_us"].get<double>(), 2100e-6);
  EXPECT_DOUBLE_EQ(w[2]["first_used_us"].get<double>(), 2500e-6);
  EXPECT_EQ(w[2]["event"], 5);
}
