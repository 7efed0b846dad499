// The AXI4-Lite interconnect between the PS master port (M_AXI_GP0) and
// the PL register files (ps7_0_axi_periph in the Vivado design): an
// address map of [base, base + size) windows, one initiator socket per
// slave. The address a slave sees is the offset in its window.
//
// An address no window holds is answered TLM_ADDRESS_ERROR_RESPONSE (AXI
// DECERR) by the interconnect itself. Every transfer, decoded or not, pays
// decode_cycles of the interconnect clock, added to the annotated delay
// (loosely timed: the initiator keeps its own local time).
//
// The interconnect belongs to the PL (the platform top maps every IP's
// register file into it), so the register path exists with or without a
// PS: its target socket may stay unbound (has_master()).
//
// One master port. The thesis has one master on this bus, the ARM of the
// PS: "With this bus, the ARM on the SoC can easily access the IP at any
// time. The PS runs a bare-metal firmware that lets us program registers
// over the USB port" (thesis A.5; §5.3.5 says so of the UART), and the
// Zynq's PS reaches PL slaves through its general-purpose master port
// M_AXI_GP0. The model's other register
// masters therefore go through that port, at the PS's idle points, paying
// the PS-to-PL latency: the host's EP0 vendor requests
// (pl/usb_control_endpoint.h) and the socket bridge (ps/ps_bridge.h). This
// also keeps the PS clock the single writer and reader of the PL's
// TimedRegisters, so timing and every output stay as they were; a second
// initiator port with arbitration is not needed and not modelled.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "models/bus/register_file.h"
#include "sim/stats.h"
#include "sim/time.h"

namespace edflow::bus {

class AxiLiteInterconnect : public sc_core::sc_module {
 public:
  // From the master; optional: a camera without a PS has none.
  tlm_utils::simple_target_socket_optional<AxiLiteInterconnect> in;
  tlm_utils::multi_passthrough_initiator_socket<AxiLiteInterconnect> out;  // to the slaves

  struct Window {
    std::string target;
    uint64_t base;
    uint64_t size;
  };

  AxiLiteInterconnect(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
                      uint32_t decode_cycles);

  // Binds `out` to the slave's socket and maps its window; overlapping
  // windows are a platform bug (std::logic_error). Before elaboration ends.
  void map(RegisterFile& slave, uint64_t base, uint64_t size);
  void map(RegisterFile& slave) { map(slave, slave.spec().base, slave.spec().size); }

  const std::vector<Window>& windows() const { return windows_; }
  // The window holding addr, or -1.
  int decode(uint64_t addr) const;
  const sim::StatGroup& stats() const { return stats_; }
  sim::StatGroup& stats() { return stats_; }
  // Whether an initiator is bound to `in` (after elaboration).
  bool has_master() const { return in.get_base_port().size() > 0; }

 private:
  void b_transport(tlm::tlm_generic_payload& p, sc_core::sc_time& delay);

  const sim::ClockDomain& clk_;
  uint32_t decode_cycles_;
  std::vector<Window> windows_;
  sim::Tick access_time_ = 0;  // of the transfer being decoded: its counters' time
  sim::StatGroup stats_;
  sim::Counter& transfers_;
  sim::Counter& decode_errors_;
};

}  // namespace edflow::bus
