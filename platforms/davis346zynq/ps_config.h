// Parameters of the PS side of the virtual DAVIS346Zynq: the firmware's
// AXI4-Lite path to the PL and the console UART (thesis §5.3.6, A.5).
// Values the sources do not give are marked "assumption".
#pragma once
#include "common/param.h"

namespace edflow::davis {

struct PsConfig {
  Param<double> axi_latency_ns{150.0, "ps.axi_latency_ns",
                               "assumption: Cortex-A9 load/store to M_AXI_GP0 and back, beyond "
                               "the interconnect and the slave (PS-to-PL latency of one access)",
                               0.0, 100000.0};
  Param<int> interconnect_cycles{2, "ps.interconnect_cycles",
                                 "assumption: AXI interconnect decode and crossbar cycles (PL clock)",
                                 0, 1000};
  Param<int> slave_cycles{2, "ps.slave_cycles",
                          "AXI4-Lite slave handshake cycles of an HLS s_axilite port (address, "
                          "data/response)",
                          0, 1000};
  Param<double> uart_baud{115200.0, "ps.uart_baud", "console UART baud rate (8N1)", 300.0,
                          4000000.0};
  Param<int> uart_fifo{64, "ps.uart_fifo", "UART RX and TX FIFO depth, bytes (Zynq UART: 64)", 1,
                       4096};

  template <class F>
  void visit(F&& f) const {
    f(axi_latency_ns), f(interconnect_cycles), f(slave_cycles), f(uart_baud), f(uart_fifo);
  }
};

}  // namespace edflow::davis
