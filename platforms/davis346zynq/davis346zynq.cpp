#include "platforms/davis346zynq/davis346zynq.h"

#include "platforms/davis346zynq/pe_roles.h"
#include "platforms/davis346zynq/register_map.h"

namespace edflow::davis {

void PlatformConfig::validate() const {
  require(aer.dvs_fifo_almost_full < aer.dvs_fifo_depth, "aer.dvs_fifo_almost_full",
          "must be below aer.dvs_fifo_depth");
  require(usb.throttle_level < usb.fifo_depth, "usb.throttle_level",
          "must be below usb.fifo_depth, or the controller never pauses");
  require(usb.max_packet_bytes % 2 == 0, "usb.max_packet_bytes",
          "must be even: the FIFO holds 16-bit words");
  require(edflow.fifo.ip_throttle < edflow.fifo.ip_input, "edflow.fifo.ip_throttle",
          "must be below edflow.fifo.ip_input");
  // ABMOF's blocks are centred on the event (reference/abmof_as_built.cpp
  // enforces it too): priced or simulated, an even side is refused alike.
  const auto& m = edflow.abmof.match;
  for (size_t s = 0; s < m.block.size(); ++s)
    require(m.block[s] % 2 == 1, m.block.element(s).c_str(),
            "must be odd (a block centred on the event)");
  edflow.efast_sae.validate();
  // rwSAE reads read_npc circle pixels a cycle from one polarity's RAM: one
  // per BRAM port (§4.3.3: "at most two read ports").
  require(edflow.efast_timing.read_npc <= memory::ports_per_cycle(edflow.efast_sae.ports),
          "efast.timing.read_npc",
          "must not exceed the ports of efast.sae.ports (" +
              std::to_string(memory::ports_per_cycle(edflow.efast_sae.ports)) + " a cycle)");
}

static bus::UsbLinkTiming usb_timing(const UsbConfig& u) {
  return {u.max_packet_bytes, u.bandwidth_mbyte_s, u.packet_overhead_bytes};
}

static std::string child(const sc_core::sc_module& m, const char* n) {
  return std::string(m.name()) + "." + n;
}

Davis346Zynq::Davis346Zynq(const sc_core::sc_module_name& name, const PlatformConfig& cfg,
                           io::EventReader& input, std::unique_ptr<io::EventWriter> host_output,
                           sim::Progress* progress, DvsStateMachine::FullCheck dvs_full_check)
    : sc_module(name),
      cfg_(cfg),
      clk_(cfg.kernel.clock_mhz),
      aer_requests_(child(*this, "aer_requests"), static_cast<size_t>(cfg.aer.sensor_backlog.get()),
                    clk_.period(), clk_.period()),
      edflow_(cfg.edflow_enabled ? std::optional<EdflowIp>(std::in_place, pe_role::kEdflow, cfg.edflow, clk_, nullptr,
                                                                   cfg.kernel.fuse_stages)
                                 : std::nullopt),
      bypass_(cfg.edflow_enabled ? std::nullopt
                                 : std::optional<pe::TokenFifo>(
                                       std::in_place, child(*this, "ip_input"),
                                       static_cast<size_t>(cfg.edflow.fifo.ip_input.get()),
                                       clk_.period(), clk_.period())),
      usb_fifo_(child(*this, "usb_fifo"), static_cast<size_t>(cfg.usb.fifo_depth.get()), clk_.period(),
                clk_.period()),
      host_(child(*this, "host"), std::move(host_output)),
      sensor_("sensor", clk_, input, aer_requests_, progress),
      controller_("davis_controller", clk_, cfg.aer, static_cast<size_t>(cfg.edflow.fifo.ip_throttle.get()),
                  aer_requests_, edflow_ ? edflow_->input() : *bypass_, tokens_, pl_regs_,
                  dvs_full_check),
      packer_("output_packer", clk_, cfg.usb, cfg.edflow_enabled, packer_input(), usb_fifo_),
      usb_("usb", ulpi_clk_, usb_timing(cfg.usb), usb_fifo_, host_,
           [this](const Finding& f) { on_finding(f); }),
      axi_interconnect_("axi_interconnect", clk_, static_cast<uint32_t>(cfg.ps.interconnect_cycles.get())),
      stream_duplicate_regs_("stream_duplicate_regs", pl_regs_, clk_),
      events_generator_regs_("events_generator_regs", pl_regs_, clk_) {
  if (!edflow_) absent_edflow_regs_.emplace(cfg.edflow, clk_);
  map_register_files();
  // The sensor's requests and the IP input are the AER block's streams
  // (power/resources.cpp, aer_memories); the USB FIFO is its own row of
  // the USB side (usb.fifo, where its block RAM is), inside usb's.
  aer_requests_.declare_power("aer");
  if (bypass_) bypass_->declare_power("aer");
  usb_fifo_.declare_power("usb.fifo");
  sim::Pe& mux = controller_.multiplexer();
  aer_requests_.bind(sensor_.local(), controller_.dvs_state_machine().local());
  if (edflow_) {
    edflow_->input().set_writer(mux.local());
    edflow_->output().set_reader(packer_.local());
  } else {
    bypass_->bind(mux.local(), packer_.local());
  }
  usb_fifo_.bind(packer_.local(), usb_.local());
  stalls_ = sim::inject_stalls(cfg.stall);
}

namespace {

// While it lives, modules made become children of `parent`: for a PL block
// built after the top's constructor (the PS attaches playback). SystemC
// parents a new module to the one on top of its hierarchy stack.
class ChildOf {
 public:
  explicit ChildOf(sc_core::sc_module& parent) { sc_core::sc_get_curr_simcontext()->hierarchy_push(&parent); }
  ~ChildOf() { sc_core::sc_get_curr_simcontext()->hierarchy_pop(); }
  ChildOf(const ChildOf&) = delete;
  ChildOf& operator=(const ChildOf&) = delete;
};

}  // namespace

void Davis346Zynq::enable_playback(sim::LocalClock& ps) {
  if (generator_) return;
  // The generator's input register, as the queue of the PS's writes it
  // takes the latest of (events_generator.h). Its output streams into the
  // switch: assumption, as deep as the x/y/ts/pol FIFOs.
  const sim::Tick p = clk_.period();
  const std::string generator = std::string(name()) + ".events_generator";
  generator_input_ = std::make_unique<sim::TimedFifo<GeneratorInput>>(generator + ".input", size_t{1} << 18, p, p);
  playback_fifo_ = std::make_unique<sim::TimedFifo<PlaybackItem>>(
      generator + ".out", static_cast<size_t>(cfg_.edflow.fifo.ip_input.get()), p, p);
  {
    const ChildOf parent(*this);
    generator_ = std::make_unique<EventsGeneratorViaFile>("events_generator", clk_, *generator_input_,
                                                          *playback_fifo_);
  }
  generator_input_->declare_power("platform");
  playback_fifo_->declare_power("platform");
  generator_input_->bind(ps, generator_->local());
  playback_fifo_->bind(generator_->local(), multiplexer().local());
  pl_regs_.generator_input = generator_input_.get();
  multiplexer().attach_playback(*playback_fifo_, pl_regs_.play_source);
  pl_regs_.play_source.bind_reader(multiplexer().local());
}

void Davis346Zynq::end_playback(sim::Tick t) {
  if (generator_input_ && !generator_input_->closed()) generator_input_->close(t);
}

pe::TokenFifo& Davis346Zynq::packer_input() {
  return edflow_ ? edflow_->output() : *bypass_;
}

void Davis346Zynq::on_finding(const Finding& f) {
  for (auto& seen : findings_)
    if (seen.code == f.code && seen.place == f.place) {
      ++seen.occurrences;
      return;
    }
  findings_.push_back(f);
}

std::vector<Finding> Davis346Zynq::findings() const {
  std::vector<Finding> all = findings_;
  if (edflow_)
    for (auto& f : edflow_->finding_log().findings()) all.push_back(f);
  return all;
}

std::vector<sim::Drop> Davis346Zynq::drops() const {
  std::vector<sim::Drop> d = {
      {sensor_.name(), "aer_backlog_full", sensor_.dropped_backlog_full(), sensor_.first_drop()},
      {controller_.dvs_state_machine().name(), "dvs_fifo_full",
       controller_.dvs_state_machine().dropped_fifo_full(), controller_.dvs_state_machine().first_drop()},
      {packer_.name(), "usb_fifo_full (words)", packer_.words_dropped(), packer_.first_drop()}};
  if (edflow_)
    d.push_back({edflow_->skip_place(), "flow_skipped_half_full", edflow_->skipped(),
                 edflow_->first_skip()});
  return d;
}

}  // namespace edflow::davis
