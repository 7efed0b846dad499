#include "platforms/davis346zynq/ps_attach.h"

#include <iostream>

#include "platforms/davis346zynq/davis346zynq.h"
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

PsAttachment::PsAttachment(Davis346Zynq& top, const PsConfig& cfg, double pl_mhz,
                           const PsRunOptions& opt)
    : pl_clk_(pl_mhz) {
  EdflowIp* ip = top.edflow();
  if (!ip) {
    own_sfast_ = std::make_unique<pe::SfastRegisters>();
    own_abmof_ = std::make_unique<pe::AbmofRegisters>();
  }
  pe::SfastRegisters& sfast = ip ? ip->sfast_registers() : *own_sfast_;
  pe::AbmofRegisters& abmof = ip ? ip->abmof_registers() : *own_abmof_;
  sub_ = std::make_unique<PsSubsystem>("ps_subsystem", cfg, pl_clk_, sfast, abmof, pl_,
                                       opt.console ? &std::cout : nullptr);
  if (ip) {
    const std::string base = ip->name();
    bind_config_reader(sfast.config, base + ".sfast_pre_process_stream");
    bind_config_reader(abmof.config, base + ".abmof_dvs_interface");
  }
  if (!opt.script.empty()) sub_->add_script(load_console_script(opt.script));
  if (opt.console) sub_->attach_terminal(0);
  if (opt.bridge_port >= 0) {
    bridge_ = std::make_unique<PsBridge>(sub_->ps(), static_cast<uint16_t>(opt.bridge_port), false);
    std::cerr << "edflow-vp: AXI4-Lite bridge listening on 127.0.0.1:" << bridge_->port()
              << " (docs/bridge.md)\n";
  }
}

nlohmann::json PsAttachment::report() const {
  nlohmann::json j = sub_->report();
  if (bridge_) j["bridge"] = {{"port", bridge_->port()}, {"requests", bridge_->requests()}};
  return j;
}

std::unique_ptr<PsAttachment> attach_ps(Davis346Zynq& top, const PsConfig& cfg, double pl_mhz,
                                        const PsRunOptions& opt) {
  if (!opt.wanted()) return nullptr;
  return std::make_unique<PsAttachment>(top, cfg, pl_mhz, opt);
}

}  // namespace edflow::davis
