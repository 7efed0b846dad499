// The two texts generated from the register tables: docs/register_map.md
// and the firmware's firmware/edflow_regs.h. tests/bus checks that the
// committed files equal these (EDFLOW_UPDATE_GENERATED=1 rewrites them).
#include <cctype>

#include <fmt/format.h>

#include "platforms/davis346zynq/register_map.h"

namespace edflow::davis {

namespace {

std::string upper(const std::string& s) {
  std::string u = s;
  for (auto& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

}  // namespace

std::string register_map_markdown() {
  std::string s =
      "# Register map of the virtual DAVIS346Zynq\n\n"
      "Generated from `platforms/davis346zynq/register_map.cpp` (the tables the register files\n"
      "are built from); `tests/bus` fails when this file differs. Regenerate with\n"
      "`EDFLOW_UPDATE_GENERATED=1 build-fw/tests/bus/bus_register_map_test`.\n\n"
      "AXI4-Lite, 32-bit words, from the PS master port M_AXI_GP0 through the interconnect.\n"
      "An address outside every window is answered with a decode error\n"
      "(`TLM_ADDRESS_ERROR_RESPONSE`); a reserved offset inside a window reads 0 and ignores\n"
      "writes, as the Vivado HLS generated slaves do. A transfer that is not one aligned word\n"
      "gets `TLM_BURST_ERROR_RESPONSE` (wrong size) or `TLM_ADDRESS_ERROR_RESPONSE` (unaligned).\n\n"
      "Access: RW read/write; RO read only (writes ignored); WO write only; RO/COR cleared on\n"
      "read; RW/SC self-clearing (a write of 1 starts an action). A status value changes in the\n"
      "simulated time at which the IP updates it; a configuration write at time t is seen by the\n"
      "IP from its first event after t (see `sim/timed_register.h`).\n\n"
      "| base | block | IP core | window |\n|---|---|---|---|\n";
  for (auto* b : register_map())
    s += fmt::format("| `{:#010x}` | {} | {} | {:#x} |\n", b->base, b->name, b->ip, b->size);
  for (auto* b : register_map()) {
    s += fmt::format("\n## {} ({}) at `{:#010x}`\n\n{}.\n\n", b->name, b->ip, b->base,
                     b->description);
    s += "| offset | register | access | reset | description |\n|---|---|---|---|---|\n";
    for (auto& r : b->registers)
      s += fmt::format("| `{:#04x}` | {} | {} | {} | {} |\n", r.offset, r.name,
                       bus::access_name(r.access), r.reset, r.description);
  }
  return s;
}

std::string register_map_c_header() {
  std::string s =
      "/* Register addresses of the DAVIS346Zynq PL, for the firmware.\n"
      " * GENERATED from platforms/davis346zynq/register_map.cpp; do not edit\n"
      " * (tests/bus fails when this file differs; EDFLOW_UPDATE_GENERATED=1\n"
      " * build-fw/tests/bus/bus_register_map_test rewrites it). See\n"
      " * docs/register_map.md for the meaning of every register. */\n"
      "#ifndef EDFLOW_REGS_H\n#define EDFLOW_REGS_H\n\n";
  for (auto* b : register_map()) {
    const std::string blk = upper(b->name);
    s += fmt::format("/* {}: {} */\n#define EDFLOW_{}_BASE 0x{:08X}u\n", b->ip, b->description,
                     blk, b->base);
    for (auto& r : b->registers)
      s += fmt::format("#define EDFLOW_{}_{} (EDFLOW_{}_BASE + 0x{:02X}u)\n", blk, upper(r.name),
                       blk, r.offset);
    s += "\n";
  }
  s += "#endif /* EDFLOW_REGS_H */\n";
  return s;
}

}  // namespace edflow::davis
