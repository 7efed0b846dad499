#include "platforms/davis346zynq/ps/ps_attach.h"

#include <iostream>
#include <stdexcept>

#include "platforms/davis346zynq/davis346zynq.h"
#include "platforms/davis346zynq/register_map.h"
#include "platforms/davis346zynq/timed_register_binding.h"

namespace edflow::davis {

namespace {

// The PE that reads a configuration register at each event is that
// register's reader: the history of PS writes is kept until it has passed,
// so it sees each write from exactly its simulated time.
void bind_config_reader(sim::TimedRegister<uint32_t>& r, const std::string& pe_path) {
  auto* pe = dynamic_cast<sim::Pe*>(sc_core::sc_find_object(pe_path.c_str()));
  if (!pe) {
    SC_REPORT_WARNING("/edflow/ps/attach",
                      (pe_path + " not found: PS writes to " + r.name() + " are not timed").c_str());
    return;
  }
  bind_ps_reader(r, pe->local());
}

}  // namespace

PsAttachment::PsAttachment(Davis346Zynq& top, const PsConfig& cfg, const PsRunOptions& opt) {
  EdflowIp* ip = top.edflow();
  pe::SfastRegisters& sfast = top.sfast_registers();
  pe::AbmofRegisters& abmof = top.abmof_registers();
  PlControlRegisters& pl = top.pl_registers();
  pl_ = &pl;
  top_ = &top;
  sub_ = std::make_unique<PsSubsystem>("ps_subsystem", cfg, top.interconnect(), sfast, abmof, pl,
                                       opt.console ? &std::cout : nullptr);
  if (!opt.firmware_elf.empty()) {
    iss_ = std::make_unique<PsIss>(sub_->ps(), cfg, opt.firmware_elf);
    sub_->ps().set_iss(iss_.get());
  }
  if (ip) {  // the top makes the IP's status exact for a bus with a master
    const std::string base = ip->name();
    bind_config_reader(sfast.config, base + ".sfast.pre_process_stream");
    bind_config_reader(abmof.config, base + ".abmof.dvs_interface");
    // EFAST in SFAST's place reads no sfast.config: its writes are never used.
    writes_.watch(top.sfast_register_file(), sfast.config, base + ".sfast.pre_process_stream");
    writes_.watch(top.abmof_register_file(), abmof.config, base + ".abmof.dvs_interface");
  }
  if (!opt.sd_files.empty() || opt.boot_playback) {
    sd_ = std::make_unique<SdCard>(opt.sd_files, opt.reader, opt.replay, cfg);
    sub_->ps().set_sd_card(sd_.get());
    top.enable_playback(sub_->ps().local());
    if (opt.boot_playback) {  // the boot configuration, before the firmware runs
      uint32_t v = kSwitchPlayback;
      top.stream_switch_register_file().access(true, stream_switch_block().find("config")->offset, &v, 0);
    }
    end_playback_when_idle(top);
  }
  if (!opt.script.empty()) sub_->add_script(load_console_script(opt.script));
  if (!opt.usb_control.empty())
    usb_ep0_ = std::make_unique<UsbControlEndpoint>(sub_->ps(), load_usb_control_script(opt.usb_control),
                                                    top.config().usb);
  if (opt.console) sub_->attach_terminal(0);
  if (opt.bridge_port > 65535)  // the command line refuses it first
    throw std::invalid_argument("--bridge " + std::to_string(opt.bridge_port) + ": a port is 0 to 65535");
  if (opt.bridge_port >= 0) {
    bridge_ = std::make_unique<PsBridge>(sub_->ps(), static_cast<uint16_t>(opt.bridge_port), false);
    std::cerr << "edflow-vp: AXI4-Lite bridge listening on 127.0.0.1:" << bridge_->port()
              << " (docs/bridge.md)\n";
  }
}

// The PS ends the playback path when it can push nothing more: the live
// recording is over and the camera is in live mode (so the run can end).
// A switch to playback after that finds the path closed (a limitation).
void PsAttachment::end_playback_when_idle(Davis346Zynq& top) {
  sub_->ps().add_idle_hook([&top](PsProcessor& ps) {
    if (!top.sensor().finished()) return;
    if ((top.pl_registers().play_source.last() & 1u) == kSwitchPlayback) return;
    top.end_playback(ps.local().now());
  });
}

nlohmann::json PsAttachment::report() const {
  nlohmann::json j = sub_->report();
  // The display mode register is stored and reads back; it drives the VGA
  // frames of --vga-frames (vga_output.h). The rest of the VGA path (VDMA,
  // video timing, DAC, thesis §5.3.4) is not modelled, and the USB output
  // is not gated by it.
  const uint32_t display = pl_->display.last();
  j["display_mode"] = {{"register", display},
                       {"mode", display == kDisplayJaer ? "jAER"
                                : display == kDisplayVga ? "VGA"
                                : display == kDisplayMixed ? "jAER and VGA" : "none"},
                       {"vga_modelled", false},
                       {"note", "the VGA output is not modelled beyond the frames of --vga-frames "
                                "(EventStreamToConstantCntFrameStream); events go to USB in every "
                                "display mode"}};
  if (sd_) {
    const auto& gen = top_->events_generator_register_file();
    j["playback"] = {{"sd_files", sd_->files()},
                     {"error", sd_->error().empty() ? nlohmann::json(nullptr) : nlohmann::json(sd_->error())},
                     {"packets", sd_->packets()},
                     {"events_read", sd_->events()},
                     {"events_pushed", gen.pushed()},
                     {"events_overwritten", top_->generator()->overwritten()},
                     {"sd_busy_us", static_cast<double>(sd_->busy()) / sim::kPsPerUs},
                     {"push_busy_us", static_cast<double>(sub_->ps().push_bus_time()) / sim::kPsPerUs}};
  }
  j["firmware"] = iss_ ? "arm" : "host";
  if (iss_) j["iss"] = iss_->report();
  if (usb_ep0_) j["usb_control"] = usb_ep0_->report();
  if (bridge_) j["bridge"] = {{"port", bridge_->port()}, {"requests", bridge_->requests()}};
  return j;
}

std::unique_ptr<PsAttachment> attach_ps(Davis346Zynq& top, const PsConfig& cfg,
                                        const PsRunOptions& opt) {
  if (!opt.wanted()) return nullptr;
  return std::make_unique<PsAttachment>(top, cfg, opt);
}

}  // namespace edflow::davis
