#include "platforms/davis346zynq/ps/ps_processor.h"

#include <cmath>
#include <thread>

#include <fmt/format.h>

#include "firmware/firmware.h"
#include "firmware/hal.h"
#include "models/bus/axi_lite_initiator.h"
#include "platforms/davis346zynq/ps/ps_iss.h"
#include "platforms/davis346zynq/register_map.h"
#include "sim/pe.h"

namespace edflow::davis {

namespace {

// Room for QEMU's translator and code cache calls (allocated lazily:
// untouched pages cost nothing for the host-compiled firmware).
constexpr size_t kThreadStackBytes = size_t{8} << 20;

PsProcessor& ps(void* ctx) { return *static_cast<PsProcessor*>(ctx); }
const uint64_t kEventsGeneratorBase = events_generator_block().base;

uint32_t hal_read(void* ctx, uint32_t addr) {
  uint32_t v = 0;
  ps(ctx).read(addr, &v);
  return v;
}
void hal_write(void* ctx, uint32_t addr, uint32_t v) { ps(ctx).write(addr, v); }
int hal_getc(void* ctx) { return ps(ctx).uart_getc(); }
void hal_putc(void* ctx, char c) { ps(ctx).uart_putc(c); }
void hal_sleep(void* ctx, uint32_t us) { ps(ctx).sleep_us(us); }
void hal_idle(void* ctx, uint32_t us) { ps(ctx).idle_us(us); }
uint64_t hal_time(void* ctx) { return ps(ctx).time_us(); }
int32_t hal_sd(void* ctx, uint32_t file, uint64_t first, uint64_t* words, uint32_t n) {
  return ps(ctx).sd_read(file, first, words, n);
}

}  // namespace

PsProcessor::PsProcessor(const sc_core::sc_module_name& name, const PsConfig& cfg, PsUart& uart)
    : sc_module(name),
      out("out"),
      cfg_(cfg),
      uart_(uart),
      clock_(this->name()),
      axi_latency_(static_cast<sim::Tick>(std::llround(cfg.axi_latency_ns * 1000.0))),
      stats_(this->name(), &access_done_),
      reads_(stats_.counter("reads", "accesses", "AXI4-Lite reads by the firmware")),
      writes_(stats_.counter("writes", "accesses", "AXI4-Lite writes by the firmware")),
      bus_errors_(stats_.counter("bus_errors", "accesses",
                                 "accesses answered with an error (a data abort on the real PS)")),
      bus_time_(stats_.counter("bus_time", "ps", "simulated time the firmware spent in bus accesses")),
      push_time_(stats_.counter("playback_push_time", "ps",
                                "of which writes to eventsGeneratorViaFile (SD-card playback)")) {
  // The PS7's own power is a fixed share of the profile; each of its bus
  // accesses is an AXI4-Lite transaction the PL's interconnect prices.
  stats_.declare_power(sim::unpriced_power(
      "the PS7 is the profile's fixed figure; its accesses are priced as the interconnect's transactions"));
  SC_THREAD(run);
  // The instruction-set simulator runs on this thread's stack, and a bus
  // access inside it may yield to the kernel there (QEMU's TCG frames).
  set_stack_size(kThreadStackBytes);
}

void PsProcessor::run() {
  if (iss_) {
    wall_start_ = std::chrono::steady_clock::now();
    iss_->run();
    park();  // the ARM firmware stopped (an error, its budget or Ctrl-C)
  }
  static edflow_hal table;  // one PS per process (SystemC: one elaboration)
  table = {hal_read, hal_write, hal_getc, hal_putc, hal_sleep, hal_idle, hal_time, hal_sd, this};
  edflow_hal_install(&table);
  wall_start_ = std::chrono::steady_clock::now();
  edflow_firmware_main();
  park();  // not reached: the firmware loops forever
}

bool PsProcessor::transfer(bool is_write, uint32_t addr, uint32_t* data) {
  const sim::Tick start = clock_.now();
  sim::Tick at = start + axi_latency_;
  clock_.advance_to(at);  // the PS cannot act before its access reaches the PL
  const sim::Tick k = sim::kernel_now();
  sc_core::sc_time delay = sim::to_sc_time(at > k ? at - k : 0);
  const auto r =
      bus::axi_lite_transfer(out, is_write, addr, is_write ? *data : 0, delay, &at, &clock_, start);
  access_done_ = at;
  bus_time_ += at - start;
  if ((addr & 0xFFFF0000u) == kEventsGeneratorBase) push_time_ += at - start;
  advance_to(at);
  if (is_write) {
    ++writes_;
    last_write_[addr] = at;
  } else {
    ++reads_;
  }
  if (!r.ok()) {
    ++bus_errors_;
    SC_REPORT_WARNING("/edflow/ps/bus_error",
                      fmt::format("{}: {} of {:#010x} answered {}", name(), is_write ? "write" : "read",
                                  addr, tlm::tlm_response_status(r.status) == tlm::TLM_ADDRESS_ERROR_RESPONSE
                                            ? "address error (DECERR)"
                                            : "an error")
                          .c_str());
    if (!is_write) *data = 0;
    return false;
  }
  if (!is_write) *data = r.data;
  return true;
}

bool PsProcessor::read(uint32_t addr, uint32_t* data) { return transfer(false, addr, data); }
bool PsProcessor::write(uint32_t addr, uint32_t data) { return transfer(true, addr, &data); }

int PsProcessor::uart_getc() {
  auto c = uart_.getc(clock_.now());
  return c ? static_cast<unsigned char>(*c) : -1;
}

void PsProcessor::uart_putc(char c) { advance_to(uart_.putc(c, clock_.now())); }

int32_t PsProcessor::sd_read(uint32_t file, uint64_t first, uint64_t* words, uint32_t n) {
  if (!sd_) return -1;
  sim::Tick cost = 0;
  const int32_t got = sd_->read(file, first, words, n, &cost);
  advance_to(clock_.now() + cost);
  return got;
}

bool PsProcessor::pl_finished() {
  for (auto* pe : sim::Pe::all())
    if (!pe->finished()) return false;
  return true;
}

void PsProcessor::park() {
  parked_ = true;
  clock_.finish();
  for (;;) sc_core::wait(never_);
}

void PsProcessor::advance_to(sim::Tick t) {
  clock_.advance_to(t);
  if (realtime_) {  // not faster than the wall clock: a person is typing
    const auto wall = std::chrono::steady_clock::now() - wall_start_;
    const auto sim_t = std::chrono::nanoseconds(clock_.now() / 1000);
    if (sim_t > wall) std::this_thread::sleep_for(sim_t - wall);
  }
  clock_.maybe_sync();
}

void PsProcessor::sleep_us(uint32_t us) {
  advance_to(clock_.now() + static_cast<sim::Tick>(us) * sim::kPsPerUs);
  if (pl_finished()) park();
}

void PsProcessor::run_idle_hooks() {
  for (auto& h : idle_hooks_) h(*this);
}

void PsProcessor::idle_us(uint32_t us) {
  run_idle_hooks();
  if (idle_cap_us_ && us > idle_cap_us_) us = idle_cap_us_;
  wait_until(clock_.now() + static_cast<sim::Tick>(us) * sim::kPsPerUs, true);
}

void PsProcessor::wait_for_interrupt(sim::Tick until, bool rx_wakes) {
  run_idle_hooks();
  if (idle_cap_us_) until = std::min(until, clock_.now() + static_cast<sim::Tick>(idle_cap_us_) * sim::kPsPerUs);
  wait_until(until, rx_wakes);
}

void PsProcessor::wait_until(sim::Tick until, bool rx_wakes) {
  // The RX interrupt ends the wait early when a byte arrives, and so does
  // other work due at a known time.
  sim::Tick wake = rx_wakes ? uart_.next_rx_arrival() : sim::kNever;
  for (auto& w : wake_sources_) wake = std::min(wake, w());
  advance_to(std::max(clock_.now(), std::min(until, wake)));
  if (pl_finished()) park();
}

}  // namespace edflow::davis
