// The socket bridge: an external client (a thread with a TCP socket, no
// SystemC) drives the AXI4-Lite bus through the PS while the PL runs; a
// write reaches the PL's TimedRegister, errors come back as "err".
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <thread>

#include "platforms/davis346zynq/register_map.h"
#include "platforms/davis346zynq/ps/ps_bridge.h"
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

// Reads the SFAST config at one event per 100 us for 2 s (paced to the wall
// clock while the bridge is open: room for a slow client on a busy machine).
class ConfigWatcher : public sim::Pe {
 public:
  SC_HAS_PROCESS(ConfigWatcher);
  ConfigWatcher(const sc_core::sc_module_name& n, const sim::ClockDomain& clk, pe::SfastRegisters& s)
      : Pe(n, clk), s_(s) {
    if constexpr (requires { s.config.bind_reader(local()); }) s.config.bind_reader(local());
    SC_THREAD(run);
  }
  std::vector<std::pair<Tick, uint32_t>> changes;

 private:
  void run() {
    uint32_t last = 0;
    for (int i = 1; i <= 20000; ++i) {
      start_item_at(static_cast<Tick>(i) * 100 * kUs);
      local().advance_to(accepted_at());
      const uint32_t v = s_.config.read(accepted_at());
      if (v != last) changes.emplace_back(accepted_at(), v);
      last = v;
      retire(1);
    }
    local().finish();
  }
  pe::SfastRegisters& s_;
};

std::vector<std::string> client(uint16_t port, const std::vector<std::string>& requests) {
  std::vector<std::string> replies;
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) return {"connect failed"};
  std::string buf;
  for (auto& r : requests) {
    const std::string line = r + "\n";
    if (::write(fd, line.data(), line.size()) < 0) break;
    if (r == "q") break;
    while (buf.find('\n') == std::string::npos) {
      char c[256];
      const ssize_t n = ::read(fd, c, sizeof c);
      if (n <= 0) return replies;
      buf.append(c, static_cast<size_t>(n));
    }
    replies.push_back(buf.substr(0, buf.find('\n')));
    buf.erase(0, buf.find('\n') + 1);
  }
  ::close(fd);
  return replies;
}

json scenario() {
  sim::ClockDomain clk(100.0);
  pe::SfastRegisters sfast{davis::sfast_block()};
  pe::AbmofRegisters abmof{davis::abmof_block()};
  davis::PlControlRegisters pl;
  davis::PsConfig cfg;
  test::PlBus pl_bus(cfg, clk, sfast, abmof, pl);
  davis::PsSubsystem sub("ps_subsystem", cfg, pl_bus.interconnect, sfast, abmof, pl, nullptr);
  davis::PsBridge bridge(sub.ps(), 0, false);
  ConfigWatcher w("watcher", clk, sfast);
  std::vector<std::string> replies;
  std::thread t([&] {
    replies = client(bridge.port(), {"w 0x43C50010 0x504", "r 0x43C50010", "r 0x60000000", "r 0x43C5003C",
                                     "frobnicate", "u 150000", "t", "q"});
  });
  sim::run_to_completion(1000 * kUs);
  t.join();
  return {{"replies", replies}, {"changes", w.changes}, {"requests", bridge.requests()}};
}

}  // namespace

TEST(Bridge, ExternalClientDrivesTheBus) {
  auto r = test::run_isolated(scenario, 120);
  ASSERT_TRUE(r.ok) << r.error;
  const json& j = r.value;
  ASSERT_EQ(j["replies"].size(), 7u) << j.dump();
  EXPECT_EQ(j["replies"][0], "ok");
  EXPECT_EQ(j["replies"][1], "ok 0x00000504") << "config reads back";
  EXPECT_EQ(j["replies"][2], "err bus") << "unmapped address: decode error";
  EXPECT_EQ(j["replies"][3], "ok 0x00000003") << "no event has run the PE's status writer here";
  EXPECT_EQ(j["replies"][4].get<std::string>().rfind("err syntax", 0), 0u);
  EXPECT_EQ(j["replies"][5], "ok");
  const std::string t = j["replies"][6];
  ASSERT_EQ(t.rfind("ok ", 0), 0u);
  EXPECT_GE(std::stoull(t.substr(3)), 150000u) << "'u' held the request until 150 ms";
  ASSERT_EQ(j["changes"].size(), 1u) << j["changes"].dump();
  EXPECT_EQ(j["changes"][0][1], 0x504u) << "the write reached the PL";
}
