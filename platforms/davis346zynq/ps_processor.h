// The Zynq PS as the firmware sees it: one Cortex-A9 running the A.5
// console firmware (firmware/, plain C) in an SC_THREAD. The firmware's
// HAL calls become TLM-2.0 b_transport calls on the M_AXI_GP0 initiator
// socket with the PS-to-PL latency annotated, UART calls go to PsUart.
//
// The PS runs on its own local time (sim::LocalClock, temporally
// decoupled) and that clock is the writer of the configuration registers
// and the reader of the status registers, so TimedRegister accesses on
// both sides are exact whatever the interleaving. Every access carries its
// exact time (bus::AccessTime).
//
// The firmware never returns. When every PL process has finished (the
// recording is over) the PS parks: its horizon becomes infinite and its
// thread waits forever, so the kernel runs out of events and the run ends.
// Firmware CPU time between HAL calls is not modelled (limitation): only
// bus accesses, UART bytes and sleeps take time.
#pragma once
#include <chrono>
#include <cstdint>
#include <functional>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "platforms/davis346zynq/ps_config.h"
#include "platforms/davis346zynq/ps_uart.h"
#include "sim/local_clock.h"
#include "sim/stats.h"

namespace edflow::davis {

class PsProcessor : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<PsProcessor> out;  // M_AXI_GP0

  SC_HAS_PROCESS(PsProcessor);
  PsProcessor(const sc_core::sc_module_name& name, const PsConfig& cfg, PsUart& uart);

  sim::LocalClock& local() { return clock_; }
  // Pace simulated time to wall-clock time (interactive console).
  void set_realtime(bool on) { realtime_ = on; }
  // Called at every idle point with the PS's time: external masters (the
  // socket bridge) run their accesses through this PS there.
  void set_idle_hook(std::function<void(PsProcessor&)> h) { idle_hook_ = std::move(h); }
  // Idle at most this long (0: as long as the firmware asks).
  void set_idle_cap_us(uint32_t us) { idle_cap_us_ = us; }
  bool parked() const { return parked_; }
  const sim::StatGroup& stats() const { return stats_; }

  // One access at the PS's local time, which it advances. False on an
  // error response (counted and reported as a warning, as a data abort
  // would be on the real chip).
  bool read(uint32_t addr, uint32_t* data);
  bool write(uint32_t addr, uint32_t data);

  // HAL entry points (see firmware/hal.h).
  int uart_getc();
  void uart_putc(char c);
  void sleep_us(uint32_t us);
  void idle_us(uint32_t us);
  uint64_t time_us() const { return clock_.now() / sim::kPsPerUs; }

 private:
  void run();
  bool transfer(bool is_write, uint32_t addr, uint32_t* data);
  void advance_to(sim::Tick t);
  static bool pl_finished();
  [[noreturn]] void park();

  const PsConfig& cfg_;
  PsUart& uart_;
  sim::LocalClock clock_;
  sim::Tick axi_latency_;
  sim::Tick access_done_ = 0;  // when the last bus access completed: its counters' time
  bool realtime_ = false;
  bool parked_ = false;
  uint32_t idle_cap_us_ = 0;
  std::chrono::steady_clock::time_point wall_start_;
  std::function<void(PsProcessor&)> idle_hook_;
  sc_core::sc_event never_;
  sim::StatGroup stats_;
  sim::Counter& reads_;
  sim::Counter& writes_;
  sim::Counter& bus_errors_;
  sim::Counter& bus_time_;
};

}  // namespace edflow::davis
