// The report section of the ARM firmware's run (output.ps.iss).
#include <cmath>

#include <fmt/format.h>

#include "firmware/zynq/zynq_ps.h"
#include "platforms/davis346zynq/ps/ps_iss.h"
#include "platforms/davis346zynq/register_map.h"

namespace edflow::davis {

namespace {

// The PS peripherals' register names (zynq_ps.h), for the report.
std::string ps_register_name(uint32_t addr) {
  static const std::pair<uint32_t, const char*> kNames[] = {
      {ZYNQ_UART0_BASE + UART_CR, "uart0.cr"},        {ZYNQ_UART0_BASE + UART_MR, "uart0.mr"},
      {ZYNQ_UART0_BASE + UART_IER, "uart0.ier"},      {ZYNQ_UART0_BASE + UART_IDR, "uart0.idr"},
      {ZYNQ_UART0_BASE + UART_IMR, "uart0.imr"},      {ZYNQ_UART0_BASE + UART_ISR, "uart0.isr"},
      {ZYNQ_UART0_BASE + UART_BAUDGEN, "uart0.baudgen"}, {ZYNQ_UART0_BASE + UART_RXTOUT, "uart0.rxtout"},
      {ZYNQ_UART0_BASE + UART_RXWM, "uart0.rxwm"},    {ZYNQ_UART0_BASE + UART_SR, "uart0.sr"},
      {ZYNQ_UART0_BASE + UART_FIFO, "uart0.fifo"},    {ZYNQ_UART0_BASE + UART_BAUDDIV, "uart0.bauddiv"},
      {GTIMER_COUNT_LO, "global_timer.count_lo"},     {GTIMER_COUNT_HI, "global_timer.count_hi"},
      {GTIMER_CONTROL, "global_timer.control"},       {PTIMER_LOAD, "private_timer.load"},
      {PTIMER_COUNTER, "private_timer.counter"},      {PTIMER_CONTROL, "private_timer.control"},
      {PTIMER_ISR, "private_timer.isr"},              {GIC_ICCICR, "gic.iccicr"},
      {GIC_ICCPMR, "gic.iccpmr"},                     {GIC_ICDDCR, "gic.icddcr"}};
  for (auto& [a, n] : kNames)
    if (a == addr) return n;
  if (addr >= GIC_ICDISER0 && addr < GIC_ICDISER0 + 12) return fmt::format("gic.icdiser{}", (addr - GIC_ICDISER0) / 4);
  if (addr >= GIC_ICDICER0 && addr < GIC_ICDICER0 + 12) return fmt::format("gic.icdicer{}", (addr - GIC_ICDICER0) / 4);
  if (addr >= GIC_ICDIPR0 && addr < GIC_ICDIPR0 + GIC_IDS) return fmt::format("gic.icdipr{}", (addr - GIC_ICDIPR0) / 4);
  return fmt::format("{:#010x}", addr);
}

}  // namespace

std::string register_name(uint32_t addr) {
  for (const bus::BlockSpec* b : register_map())
    if (addr >= b->base && addr < b->base + b->size)
      for (auto& r : b->registers)
        if (b->base + r.offset == addr) return fmt::format("{}.{}", b->name, r.name);
  return ps_register_name(addr);
}

nlohmann::json PsIss::report() const {
  nlohmann::json mmio = nlohmann::json::object();
  for (auto& [addr, a] : mmio_)
    mmio[register_name(addr)] = {{"address", fmt::format("{:#010x}", addr)}, {"reads", a.reads}, {"writes", a.writes}};
  const double cpu_us = static_cast<double>(insns_) * ps_per_insn_ / 1e6;
  // A UART more than 2 % off the line's rate garbles every byte on a real
  // link (8N1 tolerates about half a bit over ten); the model passes bytes
  // at ps.uart_baud whatever the firmware programmed, so it says so.
  const double baud = periph_.programmed_baud();
  const bool baud_ok = std::abs(baud - cfg_.uart_baud) <= 0.02 * cfg_.uart_baud;
  return {{"elf", image_.path},
          {"entry", fmt::format("{:#010x}", image_.entry)},
          {"cpu_mhz", cfg_.cpu_mhz.get()},
          {"cpi", cfg_.cpi.get()},
          {"status", stopped_ ? "stopped: " + stop_reason_ : std::string("running")},
          {"error", error_.empty() ? nlohmann::json(nullptr) : nlohmann::json(error_)},
          {"stop_pc", stopped_ ? nlohmann::json(fmt::format("{:#010x}", stop_pc_)) : nlohmann::json(nullptr)},
          {"instructions", insns_},
          {"cpu_time_us", cpu_us},
          {"wfi", {{"count", wfis_}, {"idle_us", static_cast<double>(wfi_time_) / 1e6}}},
          {"polling", {{"repeated_reads", poll_repeats_},
                       {"skipped_us", static_cast<double>(poll_skipped_) / 1e6},
                       {"note", "status polls that read the same value twice skip to its next change; "
                                "the skipped loop iterations are not counted as instructions"}}},
          {"uart", {{"tx_bytes", periph_.uart_tx_bytes()},
                    {"rx_bytes", periph_.uart_rx_bytes()},
                    {"tx_dropped", periph_.uart_tx_dropped()},
                    {"programmed_baud", periph_.programmed_baud()},
                    {"line_baud", cfg_.uart_baud.get()},
                    {"baud_matches_line", baud_ok}}},
          {"sd_calls", sd_calls_},
          {"mmio", mmio}};
}

}  // namespace edflow::davis
