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
// With the host-compiled firmware, CPU time between HAL calls is not
// modelled (limitation): only bus accesses, UART bytes and sleeps take
// time. An ARM build of the firmware runs instead on the instruction-set
// simulator (PsIss, set_iss), whose loads and stores come here as the same
// accesses and whose instructions take time.
#pragma once
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "platforms/davis346zynq/ps/ps_config.h"
#include "platforms/davis346zynq/ps/sd_card.h"
#include "platforms/davis346zynq/ps/ps_uart.h"
#include "sim/local_clock.h"
#include "sim/stats.h"

namespace edflow::davis {

class PsIss;

class PsProcessor : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<PsProcessor> out;  // M_AXI_GP0

  SC_HAS_PROCESS(PsProcessor);
  PsProcessor(const sc_core::sc_module_name& name, const PsConfig& cfg, PsUart& uart);

  sim::LocalClock& local() { return clock_; }
  // Pace simulated time to wall-clock time (interactive console).
  void set_realtime(bool on) { realtime_ = on; }
  // Called at every idle point with the PS's time: external masters (the
  // socket bridge, the USB control endpoint) run their accesses through
  // this PS there. Several hooks run in the order added.
  void add_idle_hook(std::function<void(PsProcessor&)> h) { idle_hooks_.push_back(std::move(h)); }
  // A source of work at a known time (a USB control transfer completing):
  // an idle wait ends then, as it ends when a UART byte arrives.
  void add_wake_source(std::function<sim::Tick()> next) { wake_sources_.push_back(std::move(next)); }
  // The SD card the playback firmware reads (nullptr: none).
  void set_sd_card(SdCard* sd) { sd_ = sd; }
  // Idle at most this long (0: as long as the firmware asks).
  void set_idle_cap_us(uint32_t us) { idle_cap_us_ = us; }
  bool parked() const { return parked_; }
  // Run this ARM firmware image instead of the host-compiled firmware.
  void set_iss(PsIss* iss) { iss_ = iss; }
  PsUart& uart() { return uart_; }
  // Moves the PS's time to t (never back), synchronising by the quantum.
  void advance_to(sim::Tick t);
  // A WFI: the idle hooks run, then the PS waits until `until` or an
  // earlier wake source (the UART's next byte if rx_wakes), as idle_us.
  void wait_for_interrupt(sim::Tick until, bool rx_wakes);
  static bool pl_finished();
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
  int32_t sd_read(uint32_t file, uint64_t first, uint64_t* words, uint32_t n);
  // When the last write to each address completed (the firmware's
  // register effects in time, for the report).
  const std::map<uint32_t, sim::Tick>& last_writes() const { return last_write_; }
  // Bus time of the playback pushes (writes to eventsGeneratorViaFile).
  sim::Tick push_bus_time() const { return push_time_.value(); }

 private:
  void run();
  bool transfer(bool is_write, uint32_t addr, uint32_t* data);
  void run_idle_hooks();
  void wait_until(sim::Tick until, bool rx_wakes);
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
  std::vector<std::function<void(PsProcessor&)>> idle_hooks_;
  std::vector<std::function<sim::Tick()>> wake_sources_;
  SdCard* sd_ = nullptr;
  PsIss* iss_ = nullptr;
  std::map<uint32_t, sim::Tick> last_write_;
  sc_core::sc_event never_;
  sim::StatGroup stats_;
  sim::Counter& reads_;
  sim::Counter& writes_;
  sim::Counter& bus_errors_;
  sim::Counter& bus_time_;
  sim::Counter& push_time_;
};

}  // namespace edflow::davis
