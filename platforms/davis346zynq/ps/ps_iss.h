// The PS's Cortex-A9 as an instruction-set simulator: an ARM build of the
// console firmware (an ELF32 image, firmware/zynq/) runs on Unicorn
// (Debian's libunicorn, QEMU's ARM translator, CPU model Cortex-A9) on the
// PS's SystemC thread. Memory: the OCM and DDR (ps_iss_elf.h regions).
// Loads and stores in the M_AXI_GP0 window become the PsProcessor's
// AXI4-Lite b_transport accesses (with their annotated delay); those to
// UART0, the MPCore timers and the GIC go to PsPeripherals.
//
// Time: the instructions executed, at ps.cpu_mhz and ps.cpi, advance the
// PS's local time; the CPU runs in slices of the global quantum and syncs
// with the kernel by the quantum rule of every other process. A WFI waits
// until an enabled interrupt is due (the PS's idle point: the bridge and
// the USB control endpoint run there); a status register polled twice
// from the same instruction with the same value skips ahead to its next
// change. An access outside memory or to no register, a misaligned or
// narrow access, an abort, an unknown SVC or the instruction budget stops
// the CPU with an error naming the address and the PC (the run is then
// incomplete); Ctrl-C stops it too.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "platforms/davis346zynq/ps/ps_config.h"
#include "platforms/davis346zynq/ps/ps_iss_devices.h"
#include "platforms/davis346zynq/ps/ps_iss_elf.h"
#include "sim/time.h"

struct uc_struct;

namespace edflow::davis {

class PsProcessor;

// The ARM firmware built with this simulator (the build directory's
// edflow-firmware.elf), or "" when the cross compiler was absent.
std::string shipped_firmware_elf();
// The ELF a run's --firmware choice means: "" (the default) the shipped one
// if built; "host" none (""): the host-compiled firmware; else the path.
std::string resolve_firmware(const std::string& choice);
// A register's name for reports: block.register of the PL's register map,
// or the PS peripheral's (uart0.sr, private_timer.load, ...), else hex.
std::string register_name(uint32_t addr);

class PsIss {
 public:
  // Loads and checks the image (std::invalid_argument on a bad ELF).
  PsIss(PsProcessor& ps, const PsConfig& cfg, const std::string& elf_path);
  ~PsIss();
  PsIss(const PsIss&) = delete;
  PsIss& operator=(const PsIss&) = delete;

  // The PS's memory the image may use.
  static std::vector<PsMemoryRegion> memory(const PsConfig& cfg);

  // On the PS's thread: runs the firmware until it stops (an error, the
  // budget, Ctrl-C, or the PL finished while it never idles). A WFI after
  // the PL has finished parks the PS inside, as the host firmware does.
  void run();
  const std::string& error() const { return error_; }
  bool interrupted() const { return interrupted_; }  // stopped by Ctrl-C
  nlohmann::json report() const;

  // Hooks (Unicorn callbacks; public for the C trampolines only).
  void on_code();
  uint64_t on_gp0_read(uint64_t offset);
  void on_gp0_write(uint64_t offset, uint64_t value);
  uint64_t on_periph_read(uint32_t base, uint64_t offset);
  void on_periph_write(uint32_t base, uint64_t offset, uint64_t value);
  void on_mmio_check(bool write, uint64_t addr, int size);
  void on_unmapped(int type, uint64_t addr, int size);
  void on_exception(uint32_t intno);

 private:
  struct Access {
    uint64_t reads = 0, writes = 0;
  };
  void map_memory();
  void add_hooks();
  void wait_for_interrupt();
  void sd_call();
  void fault(const std::string& what);
  void stop(const std::string& why);
  bool slice_checks();
  uint32_t pc() const;
  sim::Tick cpu_now() const;
  void sync_time();  // the PS's clock to cpu_now()
  void reanchor();   // after the clock moved on by something else
  void count(uint32_t addr, bool write);
  void poll_skip(uint32_t addr, uint32_t value);

  PsProcessor& ps_;
  const PsConfig& cfg_;
  FirmwareImage image_;
  std::vector<PsMemoryRegion> memory_;
  PsPeripherals periph_;
  uc_struct* uc_ = nullptr;
  double ps_per_insn_;
  uint64_t insns_ = 0;
  uint64_t slice_end_ = 0;
  bool slice_stop_ = false;
  bool stopped_ = false;
  bool interrupted_ = false;
  std::string error_;
  std::string stop_reason_;
  uint32_t stop_pc_ = 0;
  // Time: the PS's clock at instruction anchor_insns_ was anchor_time_.
  sim::Tick anchor_time_ = 0;
  uint64_t anchor_insns_ = 0;
  sim::Tick pl_done_at_ = sim::kNever;
  // Statistics.
  std::map<uint32_t, Access> mmio_;
  uint64_t mmio_seq_ = 0;
  struct Poll {
    uint32_t pc = 0, addr = 0, value = 0;
    uint64_t seq = 0;
  } last_read_;
  uint64_t poll_repeats_ = 0;
  sim::Tick poll_skipped_ = 0;
  uint64_t wfis_ = 0;
  sim::Tick wfi_time_ = 0;
  uint64_t sd_calls_ = 0;
};

}  // namespace edflow::davis
