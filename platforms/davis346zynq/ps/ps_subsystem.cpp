#include "platforms/davis346zynq/ps/ps_subsystem.h"

#include "platforms/davis346zynq/ps/ps_iss.h"
#include "platforms/davis346zynq/timed_register_binding.h"

namespace edflow::davis {

namespace {

template <class... R>
void bind_writer_all(sim::LocalClock& ps, R&... r) {
  (r.bind_writer(ps), ...);
}
template <class... R>
void bind_reader_all(sim::LocalClock& ps, R&... r) {
  (bind_ps_reader(r, ps), ...);
}

}  // namespace

PsSubsystem::PsSubsystem(const sc_core::sc_module_name& name, const PsConfig& cfg,
                         const sim::ClockDomain& pl_clk, pe::SfastRegisters& sfast,
                         pe::AbmofRegisters& abmof, PlControlRegisters& pl,
                         std::ostream* console_echo)
    : sc_module(name),
      uart_(cfg.uart_baud, cfg.uart_fifo, console_echo),
      xbar_("axi_interconnect", pl_clk, static_cast<uint32_t>(cfg.interconnect_cycles.get())),
      sfast_rf_("sfast_regs", sfast, pl_clk),
      abmof_rf_("abmof_regs", abmof, pl_clk),
      event_mux_rf_("event_mux_regs", pl, pl_clk),
      stream_switch_rf_("stream_switch_regs", pl, pl_clk),
      stream_duplicate_rf_("stream_duplicate_regs", pl, pl_clk),
      events_generator_rf_("events_generator_regs", pl, pl_clk),
      ps_("ps", cfg, uart_) {
  for (bus::RegisterFile* rf :
       std::initializer_list<bus::RegisterFile*>{&sfast_rf_, &abmof_rf_, &event_mux_rf_,
                                                 &stream_switch_rf_, &stream_duplicate_rf_,
                                                 &events_generator_rf_}) {
    rf->set_access_cycles(static_cast<uint32_t>(cfg.slave_cycles.get()));
    xbar_.map(*rf);
  }
  // Each IP's registers are its power; the PL's own blocks are the rest of the platform.
  sfast_rf_.declare_power("sfast.regs");
  abmof_rf_.declare_power("abmof.regs");
  for (bus::RegisterFile* rf : std::initializer_list<bus::RegisterFile*>{
           &event_mux_rf_, &stream_switch_rf_, &stream_duplicate_rf_, &events_generator_rf_})
    rf->declare_power("platform");
  ps_.out.bind(xbar_.in);
  sim::LocalClock& c = ps_.local();
  bind_writer_all(c, sfast.config, abmof.config, pl.play_source, pl.display);
  bind_reader_all(c, sfast.events_in, sfast.events_out, sfast.corners, sfast.threshold,
                  sfast.area_threshold, abmof.delta_ts, abmof.area_threshold,
                  abmof.feedback_threshold, abmof.vector_count, abmof.radius_sum,
                  abmof.average_target, pl.mux_rows, pl.mux_columns);
}

void PsSubsystem::add_script(const std::vector<ScriptEntry>& entries) {
  for (auto& e : entries) {
    uart_.queue_rx(e.at, e.keys);
    script_.push_back(e);
  }
}

void PsSubsystem::attach_terminal(int fd) {
  uart_.set_live_input(fd);
  ps_.set_realtime(true);
}

nlohmann::json PsSubsystem::report() const {
  nlohmann::json j;
  j["ps_time_us"] = ps_.parked() ? nullptr : nlohmann::json(ps_.time_us());
  j["uart"] = {{"received", uart_.received()}, {"overruns", uart_.overruns()}};
  auto& s = j["script"] = nlohmann::json::array();
  for (auto& e : script_) s.push_back({{"at_us", e.at / 1e6}, {"line", e.line}, {"action", e.text}});
  auto& writes = j["last_writes_us"] = nlohmann::json::object();
  for (auto& [addr, t] : ps_.last_writes()) writes[register_name(addr)] = t / 1e6;
  auto& lines = j["console"] = nlohmann::json::array();
  for (auto& [t, text] : uart_.lines()) lines.push_back({{"t_us", t / 1e6}, {"text", text}});
  return j;
}

}  // namespace edflow::davis
