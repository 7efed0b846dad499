// An AXI4-Lite slave as a TLM-2.0 target: a register file declared from a
// datasheet-like table (BlockSpec), one Register per row, each with its
// access policy and optional read/write hooks (STYLE.md 10).
//
// Timing follows the loosely-timed style: an access happens at the
// initiator's local time, kernel time + the annotated delay; the file adds
// its own handshake cost (access_cycles of its clock) to the delay. Hooks
// receive that time, so a hook that writes a sim::TimedRegister makes the
// change visible to the PL from exactly that moment (DESIGN.md "Registers
// and control over TLM-2.0").
//
// Errors, as an AXI4-Lite slave answers them: a transfer that is not one
// aligned 32-bit word -> TLM_BURST_ERROR_RESPONSE (wrong size) or
// TLM_ADDRESS_ERROR_RESPONSE (unaligned). A reserved offset inside the
// window reads 0 and ignores writes with OKAY, as the Vivado HLS generated
// slaves do; such accesses are counted.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "models/bus/register_spec.h"
#include "sim/stats.h"
#include "sim/time.h"

namespace edflow::bus {

class Register {
 public:
  using ReadHook = std::function<uint32_t(sim::Tick)>;
  using WriteHook = std::function<void(uint32_t, sim::Tick)>;

  explicit Register(const RegisterSpec& spec) : spec_(spec), value_(spec.reset) {}
  const RegisterSpec& spec() const { return spec_; }
  // The value read at t (applies the policy: WO reads 0, ROC clears).
  uint32_t read(sim::Tick t);
  // A write at t with byte strobes (bit i: byte i); false if ignored (RO).
  bool write(uint32_t v, uint32_t strobe_mask, sim::Tick t);
  // The stored value (without hooks or side effects), for tests and dumps.
  uint32_t stored() const { return value_; }

  // The hook supplies the value instead of the stored one; for ROC it must
  // do its own clearing (it is called once per read).
  Register& on_read(ReadHook h) {
    read_hook_ = std::move(h);
    return *this;
  }
  // Called after the stored value took the (strobe-merged) write.
  Register& on_write(WriteHook h) {
    write_hook_ = std::move(h);
    return *this;
  }

 private:
  const RegisterSpec& spec_;
  uint32_t value_;
  ReadHook read_hook_;
  WriteHook write_hook_;
};

class RegisterFile : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<RegisterFile> in;  // s_axi_config

  // The spec must outlive the file (the tables are static).
  RegisterFile(const sc_core::sc_module_name& name, const BlockSpec& spec,
               const sim::ClockDomain& clk, uint32_t access_cycles = 2);

  const BlockSpec& spec() const { return spec_; }
  Register& reg(const std::string& name);  // throws std::logic_error if unknown
  const sim::StatGroup& stats() const { return stats_; }
  sim::StatGroup& stats() { return stats_; }
  // The slave's handshake cost, cycles of its clock, per access.
  void set_access_cycles(uint32_t c) { access_cycles_ = c; }
  uint32_t access_cycles() const { return access_cycles_; }
  // While a hook runs: when the access's initiator issued it (the PS's
  // start, before its path to the PL; the access time for a direct call).
  sim::Tick issued_at() const { return issued_; }

  // The same access as a b_transport would do, at time t, for callers
  // without a socket (tests, the debug path). Returns the TLM response.
  tlm::tlm_response_status access(bool is_write, uint32_t offset, uint32_t* data, sim::Tick t,
                                  uint32_t strobe_mask = 0xF, sim::Tick issued = sim::kNever);

 protected:
  sim::StatGroup& stat_group() { return stats_; }

 private:
  void b_transport(tlm::tlm_generic_payload& p, sc_core::sc_time& delay);

  const BlockSpec& spec_;
  const sim::ClockDomain& clk_;
  uint32_t access_cycles_;
  std::vector<Register> regs_;
  std::map<uint32_t, size_t> by_offset_;
  sim::Tick access_time_ = 0;  // of the access being answered: its counters' time
  sim::Tick issued_ = 0;       // of the access being answered: its issue time
  sim::StatGroup stats_;
  sim::Counter& reads_;
  sim::Counter& writes_;
  sim::Counter& ignored_writes_;
  sim::Counter& reserved_accesses_;
  sim::Counter& errors_;
};

}  // namespace edflow::bus
