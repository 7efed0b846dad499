// AXI4-Lite as TLM-2.0: the interconnect's address map and decode errors,
// the annotated delay, and the register policies (RO, WO, clear on read,
// self-clearing, byte strobes, reserved offsets, size and alignment).
#include <gtest/gtest.h>

#include <tlm_utils/simple_initiator_socket.h>

#include "models/bus/axi_lite_initiator.h"
#include "models/bus/axi_lite_interconnect.h"
#include "models/bus/register_file.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;

namespace {

const bus::BlockSpec kBlockA{
    "a", "TestIpA", 0x40000000, 0x1000, "test block",
    {{"ctrl", 0x0, 0x5, bus::Access::RW, "rw"},
     {"status", 0x4, 0x77, bus::Access::RO, "ro"},
     {"flag", 0x8, 0x1, bus::Access::ROC, "clear on read"},
     {"key", 0xC, 0x0, bus::Access::WO, "write only"},
     {"go", 0x10, 0x0, bus::Access::WSC, "self clearing"}}};
const bus::BlockSpec kBlockB{"b", "TestIpB", 0x40010000, 0x100, "second block",
                             {{"data", 0x0, 0xAB, bus::Access::RW, "rw"}}};

struct Master : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<Master> out{"out"};
  std::function<void(Master&)> body;
  SC_HAS_PROCESS(Master);
  explicit Master(const sc_core::sc_module_name& n) : sc_module(n) { SC_THREAD(run); }
  void run() { body(*this); }
  json rd(uint64_t a) {
    sc_core::sc_time d = sc_core::SC_ZERO_TIME;
    auto r = bus::axi_lite_read(out, a, d);
    return {{"status", static_cast<int>(r.status)}, {"data", r.data}, {"delay_ps", d.value()}};
  }
  json wr(uint64_t a, uint32_t v) {
    sc_core::sc_time d = sc_core::SC_ZERO_TIME;
    auto r = bus::axi_lite_write(out, a, v, d);
    return {{"status", static_cast<int>(r.status)}, {"delay_ps", d.value()}};
  }
  int raw(unsigned len, uint64_t a) {  // a transfer of len bytes
    tlm::tlm_generic_payload p;
    unsigned char buf[8] = {};
    p.set_command(tlm::TLM_READ_COMMAND);
    p.set_address(a);
    p.set_data_ptr(buf);
    p.set_data_length(len);
    p.set_streaming_width(len);
    sc_core::sc_time d = sc_core::SC_ZERO_TIME;
    out->b_transport(p, d);
    return static_cast<int>(p.get_response_status());
  }
};

// A map of two blocks; the master runs `body` and returns what it saw.
json scenario(std::function<json(Master&)> body) {
  sim::ClockDomain clk(100.0);
  bus::AxiLiteInterconnect xbar("xbar", clk, 3);
  bus::RegisterFile a("a", kBlockA, clk, 2), b("b", kBlockB, clk, 2);
  xbar.map(a);
  xbar.map(b);
  Master m("m");
  m.out.bind(xbar.in);
  json result;
  m.body = [&](Master& self) { result = body(self); };
  bool overlap_throws = false;
  try {
    bus::RegisterFile c("c", kBlockB, clk);
    xbar.map(c, 0x40000800, 0x1000);  // inside a's window
  } catch (const std::logic_error&) {
    overlap_throws = true;
  }
  sc_core::sc_start();
  result["overlap_throws"] = overlap_throws;
  result["a_ignored"] = static_cast<const sim::Counter*>(a.stats().find("ignored_writes"))->value();
  return result;
}

json run(std::function<json(Master&)> body) {
  auto r = test::run_isolated([body] { return scenario(body); }, 60);
  EXPECT_TRUE(r.ok) << r.error;
  return r.value;
}

constexpr int kOk = tlm::TLM_OK_RESPONSE;
constexpr int kAddrErr = tlm::TLM_ADDRESS_ERROR_RESPONSE;
constexpr int kBurstErr = tlm::TLM_BURST_ERROR_RESPONSE;

}  // namespace

TEST(AxiLite, DecodesWindowsAndAnswersDecodeErrors) {
  json j = run([](Master& m) {
    return json{{"a", m.rd(0x40000000)}, {"b", m.rd(0x40010000)}, {"hole", m.rd(0x40008000)},
                {"past_b", m.rd(0x40010100)}, {"w_hole", m.wr(0x50000000, 1)}};
  });
  EXPECT_EQ(j["a"]["status"], kOk);
  EXPECT_EQ(j["a"]["data"], 0x5);
  EXPECT_EQ(j["b"]["data"], 0xAB);
  EXPECT_EQ(j["hole"]["status"], kAddrErr);
  EXPECT_EQ(j["past_b"]["status"], kAddrErr);
  EXPECT_EQ(j["w_hole"]["status"], kAddrErr);
  EXPECT_TRUE(j["overlap_throws"].get<bool>());
}

TEST(AxiLite, AnnotatesDecodeAndAccessDelay) {
  json j = run([](Master& m) { return json{{"ok", m.rd(0x40000004)}, {"err", m.rd(0x60000000)}}; });
  // 3 interconnect cycles + 2 slave cycles at 10 ns; a decode error pays only the 3.
  EXPECT_EQ(j["ok"]["delay_ps"], 50'000);
  EXPECT_EQ(j["err"]["delay_ps"], 30'000);
}

TEST(AxiLite, AccessPolicies) {
  json j = run([](Master& m) {
    json r;
    r["w_ro"] = m.wr(0x40000004, 0x1234);
    r["ro"] = m.rd(0x40000004);
    r["flag1"] = m.rd(0x40000008);
    r["flag2"] = m.rd(0x40000008);
    r["w_key"] = m.wr(0x4000000C, 0xBEEF);
    r["key"] = m.rd(0x4000000C);
    r["w_go"] = m.wr(0x40000010, 1);
    r["go"] = m.rd(0x40000010);
    r["w_ctrl"] = m.wr(0x40000000, 0xCAFE);
    r["ctrl"] = m.rd(0x40000000);
    r["reserved"] = m.rd(0x40000100);
    r["unaligned"] = m.rd(0x40000002);
    r["wide"] = m.raw(8, 0x40000000);
    r["narrow"] = m.raw(2, 0x40000000);
    return r;
  });
  EXPECT_EQ(j["w_ro"]["status"], kOk);
  EXPECT_EQ(j["ro"]["data"], 0x77) << "a write to a read-only register has no effect";
  EXPECT_EQ(j["a_ignored"], 1);
  EXPECT_EQ(j["flag1"]["data"], 1);
  EXPECT_EQ(j["flag2"]["data"], 0) << "cleared by the first read";
  EXPECT_EQ(j["key"]["data"], 0) << "write-only reads 0";
  EXPECT_EQ(j["go"]["data"], 0) << "self-clearing";
  EXPECT_EQ(j["ctrl"]["data"], 0xCAFE);
  EXPECT_EQ(j["reserved"]["status"], kOk);
  EXPECT_EQ(j["reserved"]["data"], 0);
  EXPECT_EQ(j["unaligned"]["status"], kAddrErr);
  EXPECT_EQ(j["wide"], kBurstErr);
  EXPECT_EQ(j["narrow"], kBurstErr);
}

TEST(AxiLite, HooksSeeTheAccessTimeAndByteStrobes) {
  sim::ClockDomain clk(100.0);
  bus::Register r(kBlockA.registers[0]);
  uint32_t seen = 0;
  sim::Tick at = 0;
  r.on_write([&](uint32_t v, sim::Tick t) { seen = v, at = t; });
  r.write(0xAABBCCDD, 0xF, 100);
  r.write(0x00001100, 0x2, 200);  // byte 1 only
  EXPECT_EQ(seen, 0xAABB11DDu);
  EXPECT_EQ(at, 200u);
  bus::Register flag(kBlockA.registers[2]);
  int calls = 0;
  flag.on_read([&](sim::Tick) { return static_cast<uint32_t>(++calls); });
  EXPECT_EQ(flag.read(0), 1u);
  EXPECT_EQ(flag.read(0), 2u) << "a ROC hook is called on every read and does its own clearing";
}
