// The PS peripherals the ARM firmware programs, as registers on simulated
// time (plain C++, no SystemC): the console UART0's Cadence registers over
// the PsUart byte pipe, the Cortex-A9 MPCore global timer and private
// timer (counting at CPU / 2), and as much of the GIC as decides whether
// WFI wakes (distributor and CPU-interface enables, set/clear-enable,
// priorities, the priority mask). Addresses and bits: firmware/zynq/zynq_ps.h.
//
// Interrupts are never taken (the firmware runs with IRQs masked and no
// handler): an enabled, pending interrupt only ends a WFI, which the
// architecture allows with the CPSR's I bit set.
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include "platforms/davis346zynq/ps/ps_uart.h"
#include "sim/time.h"

namespace edflow::davis {

class PsPeripherals {
 public:
  PsPeripherals(PsUart& uart, double cpu_mhz);

  // 32-bit accesses at t; false: no register at addr (the caller reports it).
  bool read(uint32_t addr, sim::Tick t, uint32_t* v);
  bool write(uint32_t addr, uint32_t v, sim::Tick t);
  // The earliest time after t at which a read of addr could return another
  // value, for a poll that saw the same value twice (t: unknown or soon).
  sim::Tick next_change(uint32_t addr, sim::Tick t) const;
  // When a WFI at t ends: the first time an interrupt that is enabled at
  // its source and in the GIC is pending (kNever: none can be).
  sim::Tick wake_time(sim::Tick t) const;

  uint64_t uart_tx_bytes() const { return tx_bytes_; }
  uint64_t uart_rx_bytes() const { return rx_bytes_; }
  uint64_t uart_tx_dropped() const { return tx_dropped_; }
  // The baud rate the firmware programmed (0: BAUDGEN not set).
  double programmed_baud() const;

 private:
  bool uart_read(uint32_t off, sim::Tick t, uint32_t* v);
  bool uart_write(uint32_t off, uint32_t v, sim::Tick t);
  uint32_t uart_status(sim::Tick t);
  bool timer_read(uint32_t addr, sim::Tick t, uint32_t* v) const;
  bool timer_write(uint32_t addr, uint32_t v, sim::Tick t);
  bool gic_read(uint32_t addr, uint32_t* v) const;
  bool gic_write(uint32_t addr, uint32_t v);
  bool routed(uint32_t id) const;  // enabled and passing the mask in the GIC
  uint64_t ticks(sim::Tick from, sim::Tick to) const;
  sim::Tick after_ticks(sim::Tick from, uint64_t n) const;
  uint32_t ptimer_counter(sim::Tick t) const;
  sim::Tick ptimer_expiry() const;  // kNever: not running

  PsUart& uart_;
  double timer_mhz_;  // CPU_3x2x
  // UART0
  uint32_t cr_ = 0, mr_ = 0, imr_ = 0, baudgen_ = 0x28B, bauddiv_ = 0xF, rxwm_ = 0x20, rxtout_ = 0;
  uint64_t tx_bytes_ = 0, rx_bytes_ = 0, tx_dropped_ = 0;
  // Global timer: the count at `gt_since`, counting while enabled.
  bool gt_on_ = false;
  uint64_t gt_count_ = 0;
  sim::Tick gt_since_ = 0;
  // Private timer: a down-counter from `pt_start_count_` at `pt_since_`.
  uint32_t pt_load_ = 0, pt_control_ = 0, pt_start_count_ = 0;
  sim::Tick pt_since_ = 0;
  bool pt_event_ = false;  // latched before the last control write
  // GIC
  uint32_t dcr_ = 0, cicr_ = 0, pmr_ = 0;
  std::array<uint32_t, 3> enabled_{};
  std::array<uint8_t, 96> priority_{};
};

}  // namespace edflow::davis
