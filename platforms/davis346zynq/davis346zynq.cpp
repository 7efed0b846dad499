#include "platforms/davis346zynq/davis346zynq.h"

namespace edflow::davis {

void PlatformConfig::validate() const {
  require(aer.dvs_fifo_almost_full < aer.dvs_fifo_depth, "aer.dvs_fifo_almost_full",
          "must be below aer.dvs_fifo_depth");
  require(usb.throttle_level < usb.fifo_depth, "usb.throttle_level",
          "must be below usb.fifo_depth, or the controller never pauses");
  require(usb.max_packet_bytes % 2 == 0, "usb.max_packet_bytes",
          "must be even: the FIFO holds 16-bit words");
}

static bus::UsbLinkTiming usb_timing(const UsbConfig& u) {
  return {u.max_packet_bytes, u.bandwidth_mbyte_s, u.packet_overhead_bytes};
}

Davis346Zynq::Davis346Zynq(const sc_core::sc_module_name& name, const PlatformConfig& cfg,
                           io::EventReader& input, std::unique_ptr<io::EventWriter> host_output,
                           sim::Progress* progress)
    : sc_module(name),
      cfg_(cfg),
      clk_(cfg.kernel.clock_mhz),
      aer_requests_(std::string(this->name()) + ".aer_requests",
                    static_cast<size_t>(cfg.aer.sensor_backlog.get()), clk_.period(),
                    clk_.period()),
      dvs_fifo_(std::string(this->name()) + ".dvs_fifo",
                static_cast<size_t>(cfg.aer.dvs_fifo_depth.get()), clk_.period(), clk_.period()),
      usb_fifo_(std::string(this->name()) + ".usb_fifo",
                static_cast<size_t>(cfg.usb.fifo_depth.get()), clk_.period(), clk_.period()),
      host_(std::string(this->name()) + ".host", std::move(host_output)),
      sensor_("sensor", clk_, input, aer_requests_, progress),
      dvs_sm_("dvs_state_machine", clk_, cfg.aer, aer_requests_, dvs_fifo_),
      mux_("multiplexer", clk_, cfg.usb, dvs_fifo_, usb_fifo_),
      usb_("usb", ulpi_clk_, usb_timing(cfg.usb), usb_fifo_, host_,
           [this](const Finding& f) { on_finding(f); }) {
  aer_requests_.bind(sensor_.local(), dvs_sm_.local());
  dvs_fifo_.bind(dvs_sm_.local(), mux_.local());
  usb_fifo_.bind(mux_.local(), usb_.local());
}

void Davis346Zynq::on_finding(const Finding& f) {
  for (auto& seen : findings_)
    if (seen.code == f.code && seen.place == f.place) {
      ++seen.occurrences;
      return;
    }
  findings_.push_back(f);
}

std::vector<sim::Drop> Davis346Zynq::drops() const {
  return {{sensor_.name(), "aer_backlog_full", sensor_.dropped_backlog_full()},
          {dvs_sm_.name(), "dvs_fifo_full", dvs_sm_.dropped_fifo_full()},
          {mux_.name(), "usb_fifo_full", mux_.words_dropped()}};
}

}  // namespace edflow::davis
