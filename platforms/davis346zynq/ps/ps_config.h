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
                               0.0, 100000.0, Unit::ns};
  Param<int> interconnect_cycles{2, "ps.interconnect_cycles",
                                 "assumption: AXI interconnect decode and crossbar cycles (PL clock)",
                                 0, 1000, Unit::cycles};
  Param<int> slave_cycles{2, "ps.slave_cycles",
                          "AXI4-Lite slave handshake cycles of an HLS s_axilite port (address, "
                          "data/response)",
                          0, 1000, Unit::cycles};
  Param<double> uart_baud{115200.0, "ps.uart_baud", "console UART baud rate (8N1)", 300.0,
                          4000000.0, Unit::baud};
  Param<int> uart_fifo{64, "ps.uart_fifo", "UART RX and TX FIFO depth, bytes (Zynq UART: 64)", 1,
                       4096, Unit::bytes};

  Param<double> sd_packet_us{200.0, "ps.sd_packet_us",
                              "assumption: fixed cost of one playback packet read from the SD card "
                              "(as built the firmware opens, seeks, reads and closes the file through "
                              "FatFs for every packet), us",
                              0.0, 1e7, Unit::us};
  Param<double> sd_mbyte_s{10.0, "ps.sd_mbyte_s",
                           "assumption: SD card read bandwidth, MB/s (SDIO default speed, 4 bits at "
                           "25 MHz: 12.5 MB/s less command overhead); 8 bytes per event",
                           0.001, 1e4, Unit::mbyte_s};

  // The Cortex-A9 that runs an ARM build of the firmware (--firmware ELF,
  // ps_iss.h); the host-compiled firmware ignores these.
  Param<double> cpu_mhz{667.0, "ps.cpu_mhz",
                        "Cortex-A9 clock of the ARM firmware's instruction-set simulation, MHz (its "
                        "timers count at half of it; the firmware's time base assumes 667)",
                        1.0, 2000.0};
  Param<double> cpi{1.0, "ps.cpi",
                    "assumption: cycles per instruction of the ARM firmware (caches, pipeline and "
                    "memory stalls not modelled beyond this average)",
                    0.1, 100.0};
  Param<int64_t> iss_max_instructions{20'000'000'000, "ps.iss_max_instructions",
                                      "instruction budget of the ARM firmware: the run stops with an "
                                      "error when it is spent (a firmware that never idles)",
                                      1, 1'000'000'000'000'000};
  Param<double> iss_drain_ms{100.0, "ps.iss_drain_ms",
                             "after the PL has finished, simulated time the ARM firmware may run "
                             "without a WFI before the PS is stopped (the run has to end), ms",
                             0.0, 1e6};
  Param<int> ddr_mbytes{512, "ps.ddr_mbytes",
                        "assumption: DDR size of the PS, MB (from 0x00100000 up to this size)", 2,
                        1024};

  template <class F>
  void visit(F&& f) const {
    f(axi_latency_ns), f(interconnect_cycles), f(slave_cycles), f(uart_baud), f(uart_fifo),
        f(sd_packet_us), f(sd_mbyte_s), f(cpu_mhz), f(cpi), f(iss_max_instructions),
        f(iss_drain_ms), f(ddr_mbytes);
  }
};

}  // namespace edflow::davis
