#include "platforms/davis346zynq/ps/ps_iss.h"

#include <unicorn/unicorn.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>
#include <tlm>

#include "firmware/zynq/zynq_ps.h"
#include "platforms/davis346zynq/ps/ps_processor.h"
#include "sim/interrupt.h"

namespace edflow::davis {

namespace {

PsIss& iss(void* user) { return *static_cast<PsIss*>(user); }

void code_hook(uc_engine*, uint64_t, uint32_t, void* u) { iss(u).on_code(); }
uint64_t gp0_read(uc_engine*, uint64_t off, unsigned, void* u) { return iss(u).on_gp0_read(off); }
void gp0_write(uc_engine*, uint64_t off, unsigned, uint64_t v, void* u) { iss(u).on_gp0_write(off, v); }
uint64_t uart_read(uc_engine*, uint64_t off, unsigned, void* u) {
  return iss(u).on_periph_read(ZYNQ_UART0_BASE, off);
}
void uart_write(uc_engine*, uint64_t off, unsigned, uint64_t v, void* u) {
  iss(u).on_periph_write(ZYNQ_UART0_BASE, off, v);
}
uint64_t mpcore_read(uc_engine*, uint64_t off, unsigned, void* u) {
  return iss(u).on_periph_read(ZYNQ_MPCORE_BASE, off);
}
void mpcore_write(uc_engine*, uint64_t off, unsigned, uint64_t v, void* u) {
  iss(u).on_periph_write(ZYNQ_MPCORE_BASE, off, v);
}
// Fires before the MMIO callbacks with the access as the instruction made
// it (an unaligned word is then split into two aligned ones).
bool mmio_check(uc_engine*, uc_mem_type type, uint64_t addr, int size, int64_t, void* u) {
  iss(u).on_mmio_check(type == UC_MEM_WRITE, addr, size);
  return true;
}
bool unmapped(uc_engine*, uc_mem_type type, uint64_t addr, int size, int64_t, void* u) {
  iss(u).on_unmapped(type, addr, size);
  return false;
}
void exception_hook(uc_engine*, uint32_t intno, void* u) { iss(u).on_exception(intno); }

void check(uc_err e, const char* what) {
  if (e != UC_ERR_OK) throw std::runtime_error(fmt::format("unicorn: {}: {}", what, uc_strerror(e)));
}

// The exceptions QEMU's ARM target raises (target/arm/cpu.h EXCP_*).
const char* exception_name(uint32_t intno) {
  switch (intno) {
    case 1: return "undefined instruction";
    case 3: return "prefetch abort";
    case 4: return "data abort";
    case 5: return "IRQ";
    case 6: return "FIQ";
    case 7: return "breakpoint (BKPT)";
    case 11: return "hypervisor call";
    case 13: return "secure monitor call";
    default: return "exception";
  }
}

bool is_wfi(uint32_t word, bool thumb) {
  if (thumb) return (word & 0xFFFFu) == 0xBF30u;
  return (word & 0x0FFFFFFFu) == 0x0320F003u;
}

constexpr uint32_t kCpsrThumb = 1u << 5;
// A WFI that nothing enabled can end returns after this long (the
// architecture allows a WFI to end spuriously): the PS keeps meeting the
// kernel, and parks once the PL has finished.
constexpr sim::Tick kLoneWfiPs = 1'000'000'000;  // 1 ms
// Instructions that touch no device are seen by no one, so a slice may be
// longer than the quantum (0: no decoupling) without changing any result:
// every device access syncs by the quantum rule itself. A slice only bounds
// how late the budget and Ctrl-C are noticed, and costs a Unicorn entry.
constexpr uint64_t kMinSliceInsns = 10'000;

}  // namespace

std::string shipped_firmware_elf() {
#ifdef EDFLOW_FIRMWARE_ELF
  std::error_code ec;
  if (std::filesystem::is_regular_file(EDFLOW_FIRMWARE_ELF, ec)) return EDFLOW_FIRMWARE_ELF;
#endif
  return {};
}

std::string resolve_firmware(const std::string& choice) {
  if (choice == "host") return {};
  if (choice.empty()) return shipped_firmware_elf();
  return choice;
}

std::vector<PsMemoryRegion> PsIss::memory(const PsConfig& cfg) {
  const uint32_t ddr_end = static_cast<uint32_t>(cfg.ddr_mbytes.get()) << 20;
  return {{"OCM (low)", ZYNQ_OCM_LOW_BASE, ZYNQ_OCM_LOW_SIZE},
          {"DDR", ZYNQ_DDR_BASE, ddr_end - ZYNQ_DDR_BASE},
          {"OCM (high)", ZYNQ_OCM_HIGH_BASE, ZYNQ_OCM_HIGH_SIZE}};
}

PsIss::PsIss(PsProcessor& ps, const PsConfig& cfg, const std::string& elf_path)
    : ps_(ps),
      cfg_(cfg),
      image_(load_firmware_elf(elf_path, memory(cfg))),
      memory_(memory(cfg)),
      periph_(ps.uart(), cfg.cpu_mhz),
      ps_per_insn_(cfg.cpi * 1e6 / cfg.cpu_mhz) {
  check(uc_open(UC_ARCH_ARM, UC_MODE_ARM, &uc_), "open");
  check(uc_ctl_set_cpu_model(uc_, UC_CPU_ARM_CORTEX_A9), "CPU model Cortex-A9");
  map_memory();
  add_hooks();
}

PsIss::~PsIss() {
  if (uc_) uc_close(uc_);
}

void PsIss::map_memory() {
  for (auto& r : memory_) check(uc_mem_map(uc_, r.base, r.size, UC_PROT_ALL), r.name.c_str());
  for (auto& s : image_.segments)  // the rest of mem_size stays zero (fresh memory)
    if (!s.bytes.empty()) check(uc_mem_write(uc_, s.addr, s.bytes.data(), s.bytes.size()), "load");
  check(uc_mmio_map(uc_, ZYNQ_GP0_BASE, ZYNQ_GP0_SIZE, gp0_read, this, gp0_write, this), "GP0 window");
  check(uc_mmio_map(uc_, ZYNQ_UART0_BASE, ZYNQ_UART_WINDOW, uart_read, this, uart_write, this), "UART0");
  check(uc_mmio_map(uc_, ZYNQ_MPCORE_BASE, ZYNQ_MPCORE_SIZE, mpcore_read, this, mpcore_write, this),
        "MPCore");
}

void PsIss::add_hooks() {
  uc_hook h;
  // Every instruction: the count is the CPU's time, and the PC of an
  // access is exact only with a per-instruction hook.
  check(uc_hook_add(uc_, &h, UC_HOOK_CODE, reinterpret_cast<void*>(code_hook), this, 1, 0), "code hook");
  const auto mem = UC_HOOK_MEM_READ | UC_HOOK_MEM_WRITE;
  check(uc_hook_add(uc_, &h, mem, reinterpret_cast<void*>(mmio_check), this, uint64_t{ZYNQ_GP0_BASE},
                    uint64_t{ZYNQ_GP0_BASE} + ZYNQ_GP0_SIZE - 1),
        "GP0 hook");
  for (uint32_t base : {ZYNQ_UART0_BASE, ZYNQ_MPCORE_BASE})
    check(uc_hook_add(uc_, &h, mem, reinterpret_cast<void*>(mmio_check), this, uint64_t{base},
                      uint64_t{base} + (base == ZYNQ_UART0_BASE ? ZYNQ_UART_WINDOW : ZYNQ_MPCORE_SIZE) - 1),
          "peripheral hook");
  check(uc_hook_add(uc_, &h, UC_HOOK_MEM_INVALID, reinterpret_cast<void*>(unmapped), this, 1, 0),
        "unmapped hook");
  check(uc_hook_add(uc_, &h, UC_HOOK_INTR, reinterpret_cast<void*>(exception_hook), this, 1, 0),
        "exception hook");
}

uint32_t PsIss::pc() const {
  uint32_t v = 0;
  uc_reg_read(uc_, UC_ARM_REG_PC, &v);
  return v;
}

sim::Tick PsIss::cpu_now() const {
  return anchor_time_ + static_cast<sim::Tick>(std::llround(static_cast<double>(insns_ - anchor_insns_) * ps_per_insn_));
}

void PsIss::reanchor() {
  anchor_time_ = ps_.local().now();
  anchor_insns_ = insns_;
}

// The anchor moves only when something else moved the clock, so the time
// of every instruction is the same however the run is sliced (the quantum
// changes speed, not results).
void PsIss::sync_time() {
  const sim::Tick t = cpu_now();
  ps_.advance_to(t);
  if (ps_.local().now() != t) reanchor();
}

void PsIss::fault(const std::string& what) {
  if (stopped_) return;
  stop_pc_ = pc();
  error_ = fmt::format("firmware {}: {} (PC {:#010x})", image_.path, what, stop_pc_);
  stop("error");
}

void PsIss::stop(const std::string& why) {
  if (stop_reason_.empty()) stop_reason_ = why;
  if (!stopped_ && stop_pc_ == 0) stop_pc_ = pc();
  stopped_ = true;
  uc_emu_stop(uc_);
}

// ---- the run loop ------------------------------------------------------

void PsIss::run() {
  const double quantum_ps = static_cast<double>(tlm::tlm_global_quantum::instance().get().value());
  const uint64_t slice = std::max(kMinSliceInsns, static_cast<uint64_t>(quantum_ps / ps_per_insn_));
  const uint64_t budget = static_cast<uint64_t>(cfg_.iss_max_instructions.get());
  reanchor();
  uint64_t start = image_.entry;
  while (!stopped_) {
    slice_end_ = std::min(insns_ + slice, budget);
    slice_stop_ = false;
    const uc_err e = uc_emu_start(uc_, start, 0xFFFFFFFFu, 0, 0);
    if (e == UC_ERR_INSN_INVALID) fault("undefined instruction");
    else if (e != UC_ERR_OK) fault(fmt::format("the CPU stopped: {}", uc_strerror(e)));
    if (stopped_) break;
    sync_time();
    uint32_t cpsr = 0;
    uc_reg_read(uc_, UC_ARM_REG_CPSR, &cpsr);
    const bool thumb = cpsr & kCpsrThumb;
    const uint32_t at = pc();
    start = at | (thumb ? 1u : 0u);
    if (!slice_stop_) {  // not the slice's end: the CPU halted
      uint32_t word = 0;
      uc_mem_read(uc_, at - (thumb ? 2 : 4), &word, sizeof word);
      if (is_wfi(word, thumb)) wait_for_interrupt();
    }
    if (!slice_checks()) break;
  }
}

// At a slice's end: the budget, Ctrl-C, a PL that has finished.
bool PsIss::slice_checks() {
  if (insns_ >= static_cast<uint64_t>(cfg_.iss_max_instructions.get())) {
    fault(fmt::format("the instruction budget ps.iss_max_instructions = {} is spent",
                      cfg_.iss_max_instructions.get()));
    return false;
  }
  if (sim::interrupt_requested()) {
    interrupted_ = true;
    stop("interrupted (Ctrl-C)");
    return false;
  }
  if (PsProcessor::pl_finished()) {
    const sim::Tick now = ps_.local().now();
    if (pl_done_at_ == sim::kNever) pl_done_at_ = now;
    if (static_cast<double>(now - pl_done_at_) >= cfg_.iss_drain_ms * 1e9) {
      stop(fmt::format("the PL had finished and the firmware did not idle within ps.iss_drain_ms = {} ms",
                       cfg_.iss_drain_ms.get()));
      return false;
    }
  }
  return true;
}

void PsIss::on_code() {
  if (++insns_ <= slice_end_) return;
  // Unicorn stops before this instruction: it runs (and counts) again in
  // the next slice, so exactly slice_end_ have run.
  --insns_;
  slice_stop_ = true;
  uc_emu_stop(uc_);
}

void PsIss::wait_for_interrupt() {
  ++wfis_;
  const sim::Tick now = ps_.local().now();
  sim::Tick wake = periph_.wake_time(now);
  if (wake == sim::kNever) wake = now + kLoneWfiPs;
  // The UART's bytes wake it only through RTRIG (in wake_time).
  ps_.wait_for_interrupt(wake, false);  // parks here once the PL has finished
  wfi_time_ += ps_.local().now() - now;
  reanchor();
}

// ---- memory-mapped I/O -------------------------------------------------

void PsIss::on_mmio_check(bool write, uint64_t addr, int size) {
  if (size != 4)
    fault(fmt::format("{}-byte {} of {:#010x}: the registers take 32-bit accesses", size,
                      write ? "write" : "read", addr));
  else if (addr % 4 != 0)
    fault(fmt::format("misaligned {} of {:#010x}", write ? "write" : "read", addr));
}

void PsIss::count(uint32_t addr, bool write) {
  auto& a = mmio_[addr];
  (write ? a.writes : a.reads) += 1;
  ++mmio_seq_;
}

uint64_t PsIss::on_gp0_read(uint64_t offset) {
  if (stopped_) return 0;
  const auto addr = static_cast<uint32_t>(ZYNQ_GP0_BASE + offset);
  sync_time();
  uint32_t v = 0;
  const bool ok = ps_.read(addr, &v);  // the load waits for its response
  reanchor();
  count(addr, false);
  if (!ok) fault(fmt::format("data abort: the read of {:#010x} was answered with an error (no PL register)", addr));
  return v;
}

void PsIss::on_gp0_write(uint64_t offset, uint64_t value) {
  if (stopped_) return;
  const auto addr = static_cast<uint32_t>(ZYNQ_GP0_BASE + offset);
  sync_time();
  const bool ok = ps_.write(addr, static_cast<uint32_t>(value));
  reanchor();
  count(addr, true);
  if (!ok) fault(fmt::format("data abort: the write of {:#010x} was answered with an error (no PL register)", addr));
}

uint64_t PsIss::on_periph_read(uint32_t base, uint64_t offset) {
  if (stopped_) return 0;
  const auto addr = static_cast<uint32_t>(base + offset);
  sync_time();
  uint32_t v = 0;
  if (!periph_.read(addr, ps_.local().now(), &v)) {
    fault(fmt::format("read of {:#010x}: no register modelled there", addr));
    return 0;
  }
  count(addr, false);
  poll_skip(addr, v);
  return v;
}

void PsIss::on_periph_write(uint32_t base, uint64_t offset, uint64_t value) {
  if (stopped_) return;
  const auto addr = static_cast<uint32_t>(base + offset);
  sync_time();
  if (!periph_.write(addr, static_cast<uint32_t>(value), ps_.local().now()))
    fault(fmt::format("write of {:#010x}: no register modelled there", addr));
  else count(addr, true);
}

// The same status value read again by the same instruction with nothing
// accessed between: a polling loop. Its next iterations would read the same
// until the register changes, so the PS's time moves there at once.
void PsIss::poll_skip(uint32_t addr, uint32_t value) {
  const Poll now{pc(), addr, value, mmio_seq_};
  const bool repeat = last_read_.pc == now.pc && last_read_.addr == addr && last_read_.value == value &&
                      last_read_.seq + 1 == now.seq;
  last_read_ = now;
  if (!repeat) return;
  ++poll_repeats_;
  const sim::Tick t = ps_.local().now();
  const sim::Tick next = periph_.next_change(addr, t);
  if (next <= t) return;
  poll_skipped_ += next - t;
  ps_.advance_to(next);
  reanchor();
}

// ---- faults and calls --------------------------------------------------

void PsIss::on_unmapped(int type, uint64_t addr, int size) {
  switch (type) {
    case UC_MEM_FETCH_UNMAPPED:
      return fault(fmt::format("instruction fetch from {:#010x}, outside memory", addr));
    case UC_MEM_FETCH_PROT:
      return fault(fmt::format("instruction fetch from {:#010x}, a device window (not memory)", addr));
    case UC_MEM_WRITE_UNMAPPED:
    case UC_MEM_WRITE_PROT:
      return fault(fmt::format("{}-byte write of {:#010x}: nothing mapped there", size, addr));
    default:
      return fault(fmt::format("{}-byte read of {:#010x}: nothing mapped there", size, addr));
  }
}

void PsIss::on_exception(uint32_t intno) {
  constexpr uint32_t kSvc = 2;  // EXCP_SWI; the PC is past the SVC
  if (intno != kSvc) return fault(fmt::format("{} (exception {})", exception_name(intno), intno));
  uint32_t cpsr = 0, word = 0;
  uc_reg_read(uc_, UC_ARM_REG_CPSR, &cpsr);
  const bool thumb = cpsr & kCpsrThumb;
  uc_mem_read(uc_, pc() - (thumb ? 2 : 4), &word, sizeof word);
  const uint32_t imm = thumb ? (word & 0xFFu) : (word & 0xFFFFFFu);
  if (imm != ZYNQ_SVC_SD_READ)
    return fault(fmt::format("SVC #{:#x}: the PS model provides only SVC #{:#x} (SD card read)", imm,
                             ZYNQ_SVC_SD_READ));
  sd_call();
}

void PsIss::sd_call() {
  ++sd_calls_;
  uint32_t at = 0;
  uc_reg_read(uc_, UC_ARM_REG_R0, &at);
  zynq_sd_request req{};
  if (uc_mem_read(uc_, at, &req, sizeof req) != UC_ERR_OK)
    return fault(fmt::format("SD card call: the request at {:#010x} is outside memory", at));
  constexpr uint32_t kMaxEvents = 1u << 20;  // 8 MB of words: beyond any packet the firmware asks
  if (req.n > kMaxEvents) return fault(fmt::format("SD card call: {} events asked (at most {})", req.n, kMaxEvents));
  std::vector<uint64_t> words(req.n);
  sync_time();
  const int32_t got = ps_.sd_read(req.file, req.first, words.data(), req.n);  // takes the card's time
  reanchor();
  if (got > 0 && uc_mem_write(uc_, req.words, words.data(), sizeof(uint64_t) * static_cast<size_t>(got)) != UC_ERR_OK)
    return fault(fmt::format("SD card call: the buffer {:#010x} ({} words) is outside memory", req.words, got));
  req.result = got;
  uc_mem_write(uc_, at + offsetof(zynq_sd_request, result), &req.result, sizeof req.result);
}

}  // namespace edflow::davis
