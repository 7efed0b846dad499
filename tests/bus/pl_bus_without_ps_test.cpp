// The PL's AXI4-Lite path exists without the PS (issue 19): the
// interconnect belongs to the camera's top and every register file to its
// block, so a master other than the PS (here the test's own initiator)
// reads a reset value that follows its parameter and writes a
// configuration register that a PE then uses. Without any master the
// bus's statistics stay out of the report.
#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <systemc>
#include <tlm_utils/simple_initiator_socket.h>

#include "io/event_stream.h"
#include "io/replay_filter.h"
#include "models/bus/axi_lite_initiator.h"
#include "platforms/davis346zynq/davis346zynq.h"
#include "platforms/davis346zynq/register_map.h"
#include "sim/run.h"
#include "sim/stats.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;

namespace {

const std::string kInput = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";
constexpr int kThresholdParam = 5;  // not the as-built 3
constexpr uint32_t kThresholdWritten = 12;

uint64_t sfast_address(const char* reg) {
  return davis::sfast_block().base + davis::sfast_block().at(reg).offset;
}

// A bus master of the test's own: at time 0 it reads SFAST's threshold
// and, if asked, sets it through sfast.config (bit 2: threshold from bits
// 15:8).
struct TestMaster : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<TestMaster> out{"out"};
  bool write;
  json result;
  SC_HAS_PROCESS(TestMaster);
  TestMaster(const sc_core::sc_module_name& n, bool w) : sc_module(n), write(w) { SC_THREAD(run); }
  void run() {
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    const auto r = bus::axi_lite_read(out, sfast_address("threshold"), delay);
    result["read_ok"] = r.ok();
    result["threshold_read"] = r.data;
    if (write) {
      const auto w = bus::axi_lite_write(out, sfast_address("config"), (1u << 2) | (kThresholdWritten << 8), delay);
      result["write_ok"] = w.ok();
    }
    result["bus_time_ps"] = delay.value();
  }
};

// One short run of the camera without a PS; `master`: with the test's
// initiator bound to the interconnect, `write`: which also writes.
json camera_run(bool master, bool write) {
  davis::PlatformConfig cfg;
  cfg.edflow.sfast.threshold = kThresholdParam;
  io::ReplayOptions replay;
  replay.to_us = 300'000;
  io::ReplayFilter input(io::open_reader(kInput), replay);
  davis::Davis346Zynq top("top", cfg, input, nullptr, nullptr, davis::DvsStateMachine::FullCheck::Fast);
  std::unique_ptr<TestMaster> m;
  if (master) {
    m = std::make_unique<TestMaster>("master", write);
    m->out.bind(top.interconnect().in);
  }
  const auto outcome = sim::run_to_completion(1000 * sim::kPsPerUs);
  const auto& reg = sim::StatRegistry::instance();
  json j = m ? m->result : json::object();
  j["deadlock"] = outcome.deadlock;
  j["threshold_in_use"] = top.sfast_registers().threshold.last();
  j["corners"] = top.sfast_registers().corners.last();
  j["events"] = top.sfast_registers().events_in.last();
  j["bus_stats_reported"] = reg.find("top.axi_interconnect") != nullptr &&
                            reg.find("top.edflow.sfast.regs") != nullptr;
  for (const auto& w : top.interconnect().windows())
    j["windows"][fmt::format("{:#x}", w.base)] = w.target;
  if (const auto* s = reg.find("top.axi_interconnect"))
    j["transfers"] = static_cast<const sim::Counter*>(s->find("transfers"))->value();
  return j;
}

json isolated(bool master, bool write) {
  auto r = test::run_isolated([=] { return camera_run(master, write); }, 120);
  EXPECT_TRUE(r.ok) << r.error;
  return r.value;
}

}  // namespace

TEST(PlBusWithoutPs, AMasterReadsAResetValueAndWritesAConfigurationThePeUses) {
  const json plain = isolated(false, false);
  const json read = isolated(true, false);
  const json set = isolated(true, true);
  for (const json* j : {&plain, &read, &set}) ASSERT_FALSE(j->value("deadlock", true)) << j->dump();
  // The reset value follows its parameter; reading it changes nothing.
  EXPECT_TRUE(read["read_ok"].get<bool>());
  EXPECT_EQ(read["threshold_read"], kThresholdParam);
  EXPECT_EQ(read["threshold_in_use"], plain["threshold_in_use"]);
  EXPECT_EQ(read["corners"], plain["corners"]);
  ASSERT_GT(plain["events"].get<uint64_t>(), 1000u) << "the run saw too few events to tell";
  // The write reaches SFAST's preProcessStream, whose threshold the
  // StreakDetector then publishes; fewer events pass the higher threshold.
  EXPECT_TRUE(set["write_ok"].get<bool>());
  EXPECT_EQ(set["threshold_in_use"], kThresholdWritten);
  EXPECT_LT(set["corners"].get<uint64_t>(), plain["corners"].get<uint64_t>());
  std::cout << "corners at threshold " << kThresholdParam << ": " << plain["corners"] << ", at " << kThresholdWritten << ": " << set["corners"] << "\n";
  EXPECT_EQ(set["events"], plain["events"]);
  // Each access pays the interconnect's and the slave's cycles (2 + 2 of 10 ns).
  EXPECT_EQ(read["bus_time_ps"], 40'000);
  EXPECT_EQ(set["bus_time_ps"], 80'000);
}

TEST(PlBusWithoutPs, TheBusIsReportedOnlyWithAMaster) {
  const json plain = isolated(false, false);
  const json read = isolated(true, false);
  EXPECT_FALSE(plain["bus_stats_reported"].get<bool>()) << "no master: no bus counters in the report";
  EXPECT_TRUE(read["bus_stats_reported"].get<bool>());
  EXPECT_EQ(read["transfers"], 1);
  // Each slave is a child of the block it configures (docs/register_map.md),
  // at the address of its description.
  const json want = {{"0x43c10000", "top.events_generator_regs"},
                     {"0x43c20000", "top.davis_controller.stream_switch_regs"},
                     {"0x43c30000", "top.davis_controller.event_mux_regs"},
                     {"0x43c40000", "top.stream_duplicate_regs"},
                     {"0x43c50000", "top.edflow.sfast.regs"},
                     {"0x43c60000", "top.edflow.abmof.regs"}};
  EXPECT_EQ(plain["windows"], want);
}
