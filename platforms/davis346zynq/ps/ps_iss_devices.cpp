#include "platforms/davis346zynq/ps/ps_iss_devices.h"

#include <algorithm>
#include <cmath>

#include "firmware/zynq/zynq_ps.h"

namespace edflow::davis {

namespace {
constexpr uint32_t kUartCrReset = 0x128;  // TX and RX disabled, stop break (UG585 B.33)
constexpr uint32_t kCtrlPrescalerShift = 8;
bool in(uint32_t addr, uint32_t base, uint32_t words) { return addr >= base && addr < base + 4 * words; }
}  // namespace

PsPeripherals::PsPeripherals(PsUart& uart, double cpu_mhz) : uart_(uart), timer_mhz_(cpu_mhz / 2) {
  cr_ = kUartCrReset;
}

bool PsPeripherals::read(uint32_t addr, sim::Tick t, uint32_t* v) {
  if (addr >= ZYNQ_UART0_BASE && addr < ZYNQ_UART0_BASE + ZYNQ_UART_WINDOW)
    return uart_read(addr - ZYNQ_UART0_BASE, t, v);
  if (in(addr, GLOBAL_TIMER_BASE, 3) || in(addr, PRIVATE_TIMER_BASE, 4)) return timer_read(addr, t, v);
  return gic_read(addr, v);
}

bool PsPeripherals::write(uint32_t addr, uint32_t v, sim::Tick t) {
  if (addr >= ZYNQ_UART0_BASE && addr < ZYNQ_UART0_BASE + ZYNQ_UART_WINDOW)
    return uart_write(addr - ZYNQ_UART0_BASE, v, t);
  if (in(addr, GLOBAL_TIMER_BASE, 3) || in(addr, PRIVATE_TIMER_BASE, 4)) return timer_write(addr, v, t);
  return gic_write(addr, v);
}

// ---- UART0 -------------------------------------------------------------

uint32_t PsPeripherals::uart_status(sim::Tick t) {
  const size_t level = uart_.rx_level(t);
  uint32_t sr = 0;
  if (level == 0) sr |= UART_SR_RXEMPTY;
  if (rxwm_ > 0 && level >= rxwm_) sr |= UART_SR_RTRIG;
  if (uart_.tx_empty_at(t) <= t) sr |= UART_SR_TXEMPTY;
  if (uart_.tx_room_at(t) > t) sr |= UART_SR_TXFULL;
  return sr;
}

bool PsPeripherals::uart_read(uint32_t off, sim::Tick t, uint32_t* v) {
  switch (off) {
    case UART_CR: *v = cr_; return true;
    case UART_MR: *v = mr_; return true;
    case UART_IMR: *v = imr_; return true;
    // RTRIG follows the RX level here (the model does not latch it).
    case UART_ISR: *v = (uart_status(t) & UART_SR_RTRIG) ? UART_INT_RTRIG : 0u; return true;
    case UART_BAUDGEN: *v = baudgen_; return true;
    case UART_RXTOUT: *v = rxtout_; return true;
    case UART_RXWM: *v = rxwm_; return true;
    case UART_SR: *v = uart_status(t); return true;
    case UART_BAUDDIV: *v = bauddiv_; return true;
    case UART_FIFO: {  // an empty FIFO reads 0
      const auto c = (cr_ & UART_CR_RX_EN) && !(cr_ & UART_CR_RX_DIS) ? uart_.getc(t) : std::nullopt;
      *v = c ? static_cast<unsigned char>(*c) : 0u;
      rx_bytes_ += c ? 1 : 0;
      return true;
    }
    default: return false;
  }
}

bool PsPeripherals::uart_write(uint32_t off, uint32_t v, sim::Tick t) {
  switch (off) {
    case UART_CR: cr_ = v & ~(UART_CR_RXRST | UART_CR_TXRST); return true;  // resets self-clear
    case UART_MR: mr_ = v; return true;
    case UART_IER: imr_ |= v; return true;
    case UART_IDR: imr_ &= ~v; return true;
    case UART_ISR: return true;  // write 1 to clear: nothing latched (see uart_read)
    case UART_BAUDGEN: baudgen_ = v & 0xFFFFu; return true;
    case UART_RXTOUT: rxtout_ = v & 0xFFu; return true;
    case UART_RXWM: rxwm_ = v & 0x3Fu; return true;
    case UART_BAUDDIV: bauddiv_ = v & 0xFFu; return true;
    case UART_FIFO:
      // A byte written while the transmitter is off or its FIFO full is
      // lost, as on the chip (the firmware polls TXFULL first).
      if (!(cr_ & UART_CR_TX_EN) || (cr_ & UART_CR_TX_DIS) || uart_.tx_room_at(t) > t) {
        ++tx_dropped_;
        return true;
      }
      uart_.putc(static_cast<char>(v & 0xFFu), t);
      ++tx_bytes_;
      return true;
    default: return false;
  }
}

double PsPeripherals::programmed_baud() const {
  if (baudgen_ < 2) return 0;  // CD 0 disables the baud generator, 1 bypasses it
  return ZYNQ_UART_REF_HZ / (static_cast<double>(baudgen_) * (bauddiv_ + 1));
}

// ---- MPCore timers -----------------------------------------------------

uint64_t PsPeripherals::ticks(sim::Tick from, sim::Tick to) const {
  if (to <= from) return 0;
  return static_cast<uint64_t>(std::floor(static_cast<double>(to - from) * timer_mhz_ / 1e6));
}

sim::Tick PsPeripherals::after_ticks(sim::Tick from, uint64_t n) const {
  return from + static_cast<sim::Tick>(std::ceil(static_cast<double>(n) * 1e6 / timer_mhz_));
}

uint32_t PsPeripherals::ptimer_counter(sim::Tick t) const {
  if (!(pt_control_ & PTIMER_CTRL_ENABLE)) return pt_start_count_;
  const uint64_t prescale = ((pt_control_ >> kCtrlPrescalerShift) & 0xFFu) + 1;
  const uint64_t n = ticks(pt_since_, t) / prescale;
  if (n < pt_start_count_) return pt_start_count_ - static_cast<uint32_t>(n);
  if (!(pt_control_ & PTIMER_CTRL_AUTO_RELOAD) || pt_load_ == 0) return 0;
  return pt_load_ - static_cast<uint32_t>((n - pt_start_count_) % (uint64_t{pt_load_} + 1));
}

sim::Tick PsPeripherals::ptimer_expiry() const {
  if (!(pt_control_ & PTIMER_CTRL_ENABLE) || pt_start_count_ == 0) return sim::kNever;
  const uint64_t prescale = ((pt_control_ >> kCtrlPrescalerShift) & 0xFFu) + 1;
  return after_ticks(pt_since_, uint64_t{pt_start_count_} * prescale);
}

bool PsPeripherals::timer_read(uint32_t addr, sim::Tick t, uint32_t* v) const {
  const uint64_t gt = gt_count_ + (gt_on_ ? ticks(gt_since_, t) : 0);
  switch (addr) {
    case GTIMER_COUNT_LO: *v = static_cast<uint32_t>(gt); return true;
    case GTIMER_COUNT_HI: *v = static_cast<uint32_t>(gt >> 32); return true;
    case GTIMER_CONTROL: *v = gt_on_ ? 1u : 0u; return true;
    case PTIMER_LOAD: *v = pt_load_; return true;
    case PTIMER_COUNTER: *v = ptimer_counter(t); return true;
    case PTIMER_CONTROL: *v = pt_control_; return true;
    case PTIMER_ISR: *v = pt_event_ || t >= ptimer_expiry() ? 1u : 0u; return true;
    default: return false;
  }
}

bool PsPeripherals::timer_write(uint32_t addr, uint32_t v, sim::Tick t) {
  if (addr <= GTIMER_CONTROL) {
    gt_count_ += gt_on_ ? ticks(gt_since_, t) : 0;
    gt_since_ = t;
    if (addr == GTIMER_CONTROL) gt_on_ = v & 1u;
    // The counter is writable only while the timer is stopped (UG585 8.4).
    else if (!gt_on_ && addr == GTIMER_COUNT_LO) gt_count_ = (gt_count_ & ~0xFFFFFFFFull) | v;
    else if (!gt_on_) gt_count_ = (gt_count_ & 0xFFFFFFFFull) | (uint64_t{v} << 32);
    return true;
  }
  // Private timer: take the state at t, then change it.
  pt_event_ = pt_event_ || t >= ptimer_expiry();
  pt_start_count_ = ptimer_counter(t);
  pt_since_ = t;
  switch (addr) {
    case PTIMER_LOAD: pt_load_ = pt_start_count_ = v; return true;  // also loads the counter
    case PTIMER_COUNTER: pt_start_count_ = v; return true;
    case PTIMER_CONTROL: pt_control_ = v & 0xFF07u; return true;
    case PTIMER_ISR: if (v & 1u) pt_event_ = false; return true;
    default: return false;
  }
}

// ---- GIC ---------------------------------------------------------------

bool PsPeripherals::gic_read(uint32_t addr, uint32_t* v) const {
  if (addr == GIC_ICCICR) *v = cicr_;
  else if (addr == GIC_ICCPMR) *v = pmr_;
  else if (addr == GIC_ICDDCR) *v = dcr_;
  else if (in(addr, GIC_ICDISER0, 3)) *v = enabled_[(addr - GIC_ICDISER0) / 4];
  else if (in(addr, GIC_ICDICER0, 3)) *v = enabled_[(addr - GIC_ICDICER0) / 4];
  else if (in(addr, GIC_ICDIPR0, GIC_IDS / 4)) {
    const uint32_t id = addr - GIC_ICDIPR0;
    *v = priority_[id] | priority_[id + 1] << 8 | priority_[id + 2] << 16 | uint32_t{priority_[id + 3]} << 24;
  } else return false;
  return true;
}

bool PsPeripherals::gic_write(uint32_t addr, uint32_t v) {
  if (addr == GIC_ICCICR) cicr_ = v & 1u;
  else if (addr == GIC_ICCPMR) pmr_ = v & 0xF8u;  // 5 priority bits implemented
  else if (addr == GIC_ICDDCR) dcr_ = v & 1u;
  else if (in(addr, GIC_ICDISER0, 3)) enabled_[(addr - GIC_ICDISER0) / 4] |= v;
  else if (in(addr, GIC_ICDICER0, 3)) enabled_[(addr - GIC_ICDICER0) / 4] &= ~v;
  else if (in(addr, GIC_ICDIPR0, GIC_IDS / 4)) {
    const uint32_t id = addr - GIC_ICDIPR0;
    for (uint32_t i = 0; i < 4; ++i) priority_[id + i] = static_cast<uint8_t>((v >> (8 * i)) & 0xF8u);
  } else return false;
  return true;
}

bool PsPeripherals::routed(uint32_t id) const {
  return (dcr_ & 1u) && (cicr_ & 1u) && (enabled_[id / 32] >> (id % 32) & 1u) && priority_[id] < pmr_;
}

// ---- WFI and polls -----------------------------------------------------

sim::Tick PsPeripherals::wake_time(sim::Tick t) const {
  sim::Tick wake = sim::kNever;
  if ((pt_control_ & PTIMER_CTRL_IRQ_ENABLE) && routed(IRQ_ID_PRIVATE_TIMER))
    wake = pt_event_ ? t : ptimer_expiry();
  // RTRIG at the first byte (RXWM 1, as the firmware sets it; a higher
  // level is not modelled for the wake-up).
  if ((imr_ & UART_INT_RTRIG) && routed(IRQ_ID_UART0) && (cr_ & UART_CR_RX_EN) && !(cr_ & UART_CR_RX_DIS))
    wake = std::min(wake, std::max(t, uart_.next_rx_arrival()));
  return wake == sim::kNever ? wake : std::max(wake, t);
}

sim::Tick PsPeripherals::next_change(uint32_t addr, sim::Tick t) const {
  sim::Tick next = sim::kNever;
  const auto later = [&next, t](sim::Tick c) {
    if (c > t) next = std::min(next, c);
  };
  if (addr == ZYNQ_UART0_BASE + UART_SR || addr == ZYNQ_UART0_BASE + UART_ISR) {
    later(uart_.next_rx_arrival());
    later(uart_.tx_room_at(t));
    later(uart_.tx_empty_at(t));
  } else if (addr == PTIMER_ISR) {
    later(ptimer_expiry());
  }
  return next == sim::kNever ? t : next;
}

}  // namespace edflow::davis
