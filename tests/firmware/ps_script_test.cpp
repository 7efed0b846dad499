// The firmware console driven by a script, on the PS model, over the
// AXI4-Lite interconnect, into the TimedRegisters the PL reads. A stand-in
// PL process reads the SFAST and ABMOF config at each of its events (as the
// first PE of each IP does) and publishes an events-in counter. Checks:
// the change reaches the PL from the write's simulated time on, the same
// with and without temporal decoupling; the console output answers from
// the PL's counters.
#include <gtest/gtest.h>

#include "platforms/davis346zynq/register_map.h"
#include "platforms/davis346zynq/ps/ps_console_script.h"
#include "platforms/davis346zynq/ps/ps_subsystem.h"
#include "tests/firmware/pl_bus.h"
#include "sim/pe.h"
#include "sim/run.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;
using sim::Tick;

namespace {

constexpr Tick kUs = sim::kPsPerUs;

// One event every 10 us for `n` events: 100 keps.
class FakeIp : public sim::Pe {
 public:
  SC_HAS_PROCESS(FakeIp);
  FakeIp(const sc_core::sc_module_name& n, const sim::ClockDomain& clk, pe::SfastRegisters& s,
         pe::AbmofRegisters& a, int events)
      : Pe(n, clk), s_(s), a_(a), events_(events) {
    if constexpr (requires { s.config.bind_reader(local()); }) {
      s.config.bind_reader(local());
      a.config.bind_reader(local());
    }
    s.events_in.bind_writer(local());
    SC_THREAD(run);
  }
  std::vector<std::array<uint64_t, 3>> changes;  // time, sfast config, abmof config

 private:
  void run() {
    uint32_t sc = 0, ac = 0;
    for (int i = 1; i <= events_; ++i) {
      start_item_at(static_cast<Tick>(i) * 10 * kUs);
      // Publish the horizon before waiting on the PS: it cannot act before
      // this event, and the PS may be waiting for exactly that.
      local().advance_to(accepted_at());
      const uint32_t s = s_.config.read(accepted_at()), a = a_.config.read(accepted_at());
      if (s != sc || a != ac) changes.push_back({accepted_at(), s, a});
      sc = s, ac = a;
      s_.events_in.write(static_cast<uint32_t>(i), accepted_at());
      retire(1);
    }
    clock_finish();
  }
  void clock_finish() { local().finish(); }
  pe::SfastRegisters& s_;
  pe::AbmofRegisters& a_;
  int events_;
};

const char* kScript =
    "# at 200 ms set the area event count threshold to 1000\n"
    "at 200 ms set k 1000\n"
    "at 300 ms toggle abmof_mode   # ABMOF for every event\n"
    "at 350 ms set sfast_threshold 7\n"
    "at 420 ms show event_rate\n";

json scenario(Tick quantum) {
  sim::ClockDomain clk(100.0);
  pe::SfastRegisters sfast{davis::sfast_block()};
  pe::AbmofRegisters abmof{davis::abmof_block()};
  davis::PlControlRegisters pl;
  davis::PsConfig cfg;
  test::PlBus pl_bus(cfg, clk, sfast, abmof, pl);
  davis::PsSubsystem sub("ps_subsystem", cfg, pl_bus.interconnect, sfast, abmof, pl, nullptr);
  sub.add_script(davis::parse_console_script(kScript));
  FakeIp ip("ip", clk, sfast, abmof, 50000);  // 500 ms
  auto out = sim::run_to_completion(quantum);
  json j;
  j["deadlock"] = out.deadlock;
  j["changes"] = ip.changes;
  j["report"] = sub.report();
  j["transcript"] = sub.uart().transcript();
  std::string console;
  for (auto& l : j["report"]["console"]) console += l["text"].get<std::string>() + "\n";
  j["console"] = console;
  return j;
}

json run(Tick quantum) {
  auto r = test::run_isolated([quantum] { return scenario(quantum); }, 120);
  EXPECT_TRUE(r.ok) << r.error;
  return r.value;
}

}  // namespace

TEST(PsScript, RegisterChangesReachThePlFromTheirSimulatedTime) {
  const json j = run(1000 * kUs);
  ASSERT_FALSE(j["deadlock"].get<bool>());
  const auto& ch = j["changes"];
  ASSERT_EQ(ch.size(), 3u) << ch.dump();
  // "j1000\r" is 6 bytes at 115200 baud (86.8 us each): the write lands
  // just after 200.52 ms; the first event after it sees k = 1000 in both IPs.
  const Tick t_k = ch[0][0];
  EXPECT_GT(t_k, 200'520 * kUs);
  EXPECT_LT(t_k, 200'600 * kUs);
  // Both IPs' writes (ABMOF, then SFAST) land between two events.
  EXPECT_EQ(ch[0][2], (1000u << 8) | 1u);
  EXPECT_EQ(ch[0][1], (1000u << 8) | 8u);
  // 'g' at 300 ms: all events are corners (SFAST bit 0).
  EXPECT_GT(ch[1][0].get<Tick>(), 300'080 * kUs);
  EXPECT_LT(ch[1][0].get<Tick>(), 300'200 * kUs);
  EXPECT_EQ(ch[1][1], 0x1u);
  EXPECT_EQ(ch[1][2], (1000u << 8) | 1u) << "ABMOF config unchanged";
  EXPECT_EQ(ch[2][1], (7u << 8) | 0x4u | 0x1u) << "threshold 7, mode kept";
  EXPECT_GT(ch[2][0].get<Tick>(), 350'260 * kUs);
}

TEST(PsScript, SameChangeTimesWithAndWithoutDecoupling) {
  const json ref = run(0);
  for (Tick q : {Tick{100} * kUs, Tick{100'000} * kUs}) {
    const json j = run(q);
    EXPECT_EQ(j["changes"], ref["changes"]) << "quantum " << q;
    EXPECT_EQ(j["console"], ref["console"]) << "quantum " << q;
  }
}

TEST(PsScript, ConsoleAnswersFromThePlCounters) {
  const json j = run(1000 * kUs);
  const std::string console = j["console"];
  ASSERT_FALSE(console.empty()) << j["transcript"] << j["report"].dump();
  EXPECT_NE(console.find("ABMOF and SFAST area event cnt threshold set to 1000"), std::string::npos)
      << console;
  EXPECT_NE(console.find("ABMOF calculating mode: all events"), std::string::npos);
  // One event per 10 us: the firmware's 100 ms window measures 100 keps.
  EXPECT_NE(console.find("Event rate: 100000 eps"), std::string::npos) << console;
}

TEST(PsScript, ScriptErrorsNameTheLine) {
  EXPECT_THROW(davis::parse_console_script("at 5 parsecs set k 3\n"), std::invalid_argument);
  try {
    davis::parse_console_script("at 1 ms set k 700\nat 2 ms frobnicate\n", "s.txt");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("s.txt:2"), std::string::npos) << e.what();
  }
  auto e = davis::parse_console_script("at 1.5 s keys \"j7#00\\r\"  # comment\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].at, 1'500'000 * kUs);
  EXPECT_EQ(e[0].keys, "j7#00\r");
}

TEST(PsScript, BusLatencyComesFromTheParameters) {
  // Each access costs ps.axi_latency_ns + interconnect and slave cycles:
  // with 1 us per access the firmware's bus time grows accordingly.
  auto r = test::run_isolated([] {
    sim::ClockDomain clk(100.0);
    pe::SfastRegisters sfast{davis::sfast_block()};
    pe::AbmofRegisters abmof{davis::abmof_block()};
    davis::PlControlRegisters pl;
    davis::PsConfig cfg;
    cfg.axi_latency_ns = 930.0;  // + 2 + 5 cycles of 10 ns = 1 us
    cfg.interconnect_cycles = 2;
    cfg.slave_cycles = 5;
    test::PlBus pl_bus(cfg, clk, sfast, abmof, pl);
    davis::PsSubsystem sub("ps_subsystem", cfg, pl_bus.interconnect, sfast, abmof, pl, nullptr);
    FakeIp ip("ip", clk, sfast, abmof, 1000);
    sim::run_to_completion(0);
    const auto* reads = static_cast<const sim::Counter*>(sub.ps().stats().find("reads"));
    const auto* writes = static_cast<const sim::Counter*>(sub.ps().stats().find("writes"));
    const auto* t = static_cast<const sim::Counter*>(sub.ps().stats().find("bus_time"));
    return json{{"n", reads->value() + writes->value()}, {"t", t->value()}};
  }, 60);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_GT(r.value["n"].get<uint64_t>(), 0u);
  EXPECT_EQ(r.value["t"].get<uint64_t>(), r.value["n"].get<uint64_t>() * 1'000'000u);
}
