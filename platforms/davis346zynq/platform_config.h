// Parameters of the virtual DAVIS346Zynq outside the EDFLOW IPs: clock,
// sensor interface, DAVIS controller FIFOs, USB link, replay and kernel.
// Sources: thesis §5.3.3 (AER), §5.3.5 and A.4 (USB), DESIGN.md (as-built
// FIFO depths from the public sources). Values the sources do not give are
// marked "assumption" in their description.
#pragma once
#include "common/param.h"

namespace edflow::davis {

struct AerConfig {
  Param<int> sensor_backlog{256, "aer.sensor_backlog",
                            "assumption: requests the sensor's arbiter can hold while the AER "
                            "handshake is busy; beyond it events are lost at the sensor",
                            1, 1 << 20, Unit::events};
  Param<int> row_cycles{12, "aer.row_cycles",
                        "DVS state machine cycles for a row address word (§5.3.3: a different-"
                        "row event costs row + column = 20 cycles, 5 Meps)",
                        1, 10000, Unit::cycles};
  Param<int> col_cycles{8, "aer.col_cycles",
                        "cycles per further column address on the same row (§5.3.3: 8)", 1,
                        10000, Unit::cycles};
  Param<int> second_col_cycles{5, "aer.second_col_cycles",
                               "cycles from the first to the second event of a row (§5.3.3: 5)",
                               1, 10000, Unit::cycles};
  Param<int> dvs_fifo_depth{2048, "aer.dvs_fifo_depth", "DAVIS controller DVS event FIFO depth",
                            1, 1 << 22, Unit::words, Hw::estimated};
  Param<int> dvs_fifo_width{15, "aer.dvs_fifo_width",
                            "bits per word of the DVS event FIFO (EVENT_WIDTH of the DAVIS logic: "
                            "15); the address words need 11",
                            11, 72, Unit::bits, Hw::estimated};
  Param<int> dvs_fifo_almost_full{18, "aer.dvs_fifo_almost_full",
                                  "free entries left when the FIFO reads as full (as built: 18)",
                                  0, 1 << 22, Unit::words};

  template <class F>
  void visit(F&& f) const {
    f(sensor_backlog), f(row_cycles), f(col_cycles), f(second_col_cycles), f(dvs_fifo_depth),
        f(dvs_fifo_width), f(dvs_fifo_almost_full);
  }
};

struct UsbConfig {
  Param<int> fifo_depth{16384, "usb.fifo_depth", "USB FIFO depth in 16-bit words (as built)", 1,
                        1 << 24, Unit::words, Hw::estimated};
  Param<int> throttle_level{10001, "usb.throttle_level",
                            "USB FIFO level above which the controller stops reading the DVS "
                            "FIFO (programmable full flag, as built)",
                            1, 1 << 24, Unit::words};
  Param<int> max_packet_bytes{1024, "usb.max_packet_bytes",
                              "bulk IN packet size limit (as built 1024; USB 2.0 high speed "
                              "allows 512)",
                              2, 65536, Unit::bytes};
  Param<double> bandwidth_mbyte_s{40.0, "usb.bandwidth_mbyte_s",
                                  "assumption: sustained bulk payload bandwidth, MB/s (480 Mbit/s "
                                  "line rate less protocol and host scheduling; above 60 is a "
                                  "what-if beyond USB 2.0)",
                                  0.001, 1e6, Unit::mbyte_s};
  Param<int> packet_overhead_bytes{20, "usb.packet_overhead_bytes",
                                   "assumption: per-packet cost of token, PID, CRC, handshake "
                                   "and inter-packet gaps, in byte times",
                                   0, 10000, Unit::bytes};
  Param<bool> drop_when_full{false, "usb.drop_when_full",
                             "true: the back end drops words when the USB FIFO is full; false: "
                             "it stalls (back-pressure into the pipeline)",
                             false, true, Unit::none, Hw::unmodelled};

  Param<int> control_stage_microframes{
      1, "usb.control_stage_microframes",
      "assumption: microframes (125 us at high speed, thesis A.4) from one stage of an EP0 control "
      "transfer to the next (the host schedules one stage per microframe)",
      1, 8000};

  template <class F>
  void visit(F&& f) const {
    f(fifo_depth), f(throttle_level), f(max_packet_bytes), f(bandwidth_mbyte_s),
        f(packet_overhead_bytes), f(drop_when_full), f(control_stage_microframes);
  }
};

struct KernelConfig {
  Param<double> clock_mhz{100.0, "clock_mhz", "PL clock of the controller and the IPs (§6, Table 6.2)",
                          1.0, 1000.0, Unit::mhz, Hw::estimated};
  Param<double> quantum_us{1000.0, "quantum_us",
                           "temporal decoupling quantum; 0 turns decoupling off (results are "
                           "the same, only speed changes)",
                           0.0, 1e9, Unit::us};
  Param<bool> fuse_stages{true, "fuse_stages",
                          "run each EDFLOW stage chain (ABMOF; SFAST or EFAST, but SFAST keeps a thread "
                          "per PE while the PS is attached) on one thread in item order "
                          "(models/pe/stage_chain.h); false: one thread per PE (results are the same, "
                          "only speed changes)",
                          false, true};

  template <class F>
  void visit(F&& f) const {
    f(clock_mhz), f(quantum_us), f(fuse_stages);
  }
};

}  // namespace edflow::davis
