// The two texts generated from the register descriptions: docs/register_map.md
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
      "Generated from the register descriptions, each beside its IP\n"
      "(`platforms/davis346zynq/edflow/sfast_register_desc.cpp`, `abmof_register_desc.cpp`,\n"
      "`pl/pl_register_desc.cpp`), from which the register files, the IPs' timed registers and\n"
      "their status in the report are made; `tests/bus` fails when this file differs. A reset\n"
      "value that follows a parameter is shown as built, with the parameter (`edflow-vp run\n"
      "--set sfast.threshold=5` makes the threshold register reset to 5). Regenerate with\n"
      "`EDFLOW_UPDATE_GENERATED=1 build-fw/tests/bus/bus_register_map_test`.\n\n"
      "AXI4-Lite, 32-bit words. The interconnect belongs to the PL (`top.axi_interconnect`)\n"
      "and each register file to the block it configures (`top.edflow.sfast.regs`,\n"
      "`top.edflow.abmof.regs`, `top.davis_controller.event_mux_regs` and `stream_switch_regs`,\n"
      "`top.stream_duplicate_regs`, `top.events_generator_regs`), so the path exists in every\n"
      "camera, with or without the PS. Its one master is the PS port M_AXI_GP0; the host's EP0\n"
      "vendor requests and the socket bridge go through it (`models/bus/axi_lite_interconnect.h`).\n"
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
      s += fmt::format("| `{:#04x}` | {} | {} | {}{} | {} |\n", r.offset, r.name,
                       bus::access_name(r.access), r.reset,
                       r.reset_from ? fmt::format(" (`{}`)", r.reset_from) : std::string(),
                       r.description);
  }
  s += R"(
## What the mode registers drive

- **Play mode** (`stream_switch.config`, console `a`/`b`, thesis A.5): bit 0 selects the
  event source of the IPs. 0: the DVS through the DAVIS controller. 1: SD-card playback:
  the firmware reads a packet of "events per packet" events (console `u`/`w`, default 1000)
  from SD card file `x`, and pushes each into `events_generator` (`event_lo`, `event_hi`,
  `event_vld`: three writes per event, as the public firmware does). The input not selected
  is not read: during playback the DVS FIFO fills and the DVS state machine drops live
  events. Timestamps are the file's (the generator passes bits 63:32 on unchanged). At the
  end of the file the firmware returns to live mode. Modelled only when the run has an SD
  card (`edflow-vp run --play-mode sd` or `--sd-file`); otherwise the register is stored and
  reads back, and a switch to playback finds no card (the console says so). Timing: the PS's
  AXI4-Lite writes as for any access, plus `ps.sd_packet_us` per packet and 8 bytes per
  event at `ps.sd_mbyte_s` for the card (assumptions; the thesis gives none).
- **Display mode** (`stream_duplicate.config`, console `c`/`d`): stored and read back. With
  `edflow-vp run --vga-frames DIR` (`--vga-mode slice|ts|flow`) the events it sends to VGA
  (1 VGA, 2 both) go to EventStreamToConstantCntFrameStream (thesis §5.3.4), which writes
  a PNG frame every `vga.frame_ms` (default 10 ms): event counts (0x14 per event), the most
  recent timestamp, or the EDFLOW flow (hue: direction, brightness: length). The rest of
  the VGA path (VDMA, video timing controller, DAC) is not modelled, and the USB output is
  not gated by this register: events go to USB in every display mode (reported as
  `output.ps.display_mode`; the frames in `output.vga`).
- **Events per packet and SD card file** (console `w`, `x`): firmware variables, used by
  the playback loop.

## USB endpoint 0 vendor requests

The host reaches the same registers through control transfers on endpoint 0 (thesis
§5.3.5; `edflow-vp run --usb-control FILE`, lines `at 150 ms write sfast.config 0x704` or
`at 300 ms read abmof.area_threshold`, a register by `block.register` name or address).
Setup packet (assumption: the thesis gives no codes): bmRequestType 0x40, bRequest 0xB0 for
a write; 0xC0, 0xB1 for a read; wValue = address bits 15:0, wIndex = address bits 31:16,
wLength 4; the value in the data stage. The transfer starts at the first 125 us microframe
at or after its time; setup, data and status stages come `usb.control_stage_microframes`
apart. A write reaches the register at the status stage (it takes effect when the transfer
completes); a read takes it at the data stage. An address without a register, or a write
to a read-only register, is answered STALL in the data stage, as is an AXI error response.
Each transfer is reported in `output.ps.usb_control`. The accesses go through the PS's
master port at its idle points (the PS wakes for them), as the socket bridge's do
([bridge.md](bridge.md)), so they pay `ps.axi_latency_ns` and may wait for the end of a
playback packet (as built the USB controller would be a PL master of its own).
)";
  return s;
}

std::string register_map_c_header() {
  std::string s =
      "/* Register addresses of the DAVIS346Zynq PL, for the firmware.\n"
      " * GENERATED from the register descriptions (register_map.h); do not edit\n"
      " * (tests/bus fails when this file differs; EDFLOW_UPDATE_GENERATED=1\n"
      " * build-fw/tests/bus/bus_register_map_test rewrites it). See\n"
      " * docs/register_map.md for the meaning of every register. _RESET: the\n"
      " * as-built reset value of a register that does not reset to 0 (the\n"
      " * parameter it follows may change it in a run). */\n"
      "#ifndef EDFLOW_REGS_H\n#define EDFLOW_REGS_H\n\n";
  for (auto* b : register_map()) {
    const std::string blk = upper(b->name);
    s += fmt::format("/* {}: {} */\n#define EDFLOW_{}_BASE 0x{:08X}u\n", b->ip, b->description,
                     blk, b->base);
    for (auto& r : b->registers)
      s += fmt::format("#define EDFLOW_{}_{} (EDFLOW_{}_BASE + 0x{:02X}u)\n", blk, upper(r.name),
                       blk, r.offset);
    for (auto& r : b->registers)
      if (r.reset != 0) s += fmt::format("#define EDFLOW_{}_{}_RESET {}u\n", blk, upper(r.name), r.reset);
    s += "\n";
  }
  s += "#endif /* EDFLOW_REGS_H */\n";
  return s;
}

}  // namespace edflow::davis
