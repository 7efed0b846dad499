// The PL's AXI4-Lite bus of the virtual camera: the interconnect maps the
// register file of every block of the register map, each at the address of
// its description (register_map.h, the one source of the address map).
#include <stdexcept>
#include <string>
#include <vector>

#include "platforms/davis346zynq/davis346zynq.h"
#include "platforms/davis346zynq/register_map.h"

namespace edflow::davis {

pe::SfastRegisters& Davis346Zynq::sfast_registers() {
  return edflow_ ? edflow_->sfast_registers() : absent_edflow_regs_->sfast;
}

pe::AbmofRegisters& Davis346Zynq::abmof_registers() {
  return edflow_ ? edflow_->abmof_registers() : absent_edflow_regs_->abmof;
}

SfastRegisterFile& Davis346Zynq::sfast_register_file() {
  return edflow_ ? edflow_->sfast_register_file() : absent_edflow_regs_->sfast_file;
}

AbmofRegisterFile& Davis346Zynq::abmof_register_file() {
  return edflow_ ? edflow_->abmof_register_file() : absent_edflow_regs_->abmof_file;
}

std::vector<bus::RegisterFile*> Davis346Zynq::register_files() {
  return {&sfast_register_file(),           &abmof_register_file(),  &controller_.event_mux_regs(),
          &controller_.stream_switch_regs(), &stream_duplicate_regs_, &events_generator_regs_};
}

void Davis346Zynq::map_register_files() {
  for (bus::RegisterFile* rf : register_files()) {
    rf->set_access_cycles(static_cast<uint32_t>(cfg_.ps.slave_cycles.get()));
    axi_interconnect_.map(*rf);
  }
  // One AXI4-Lite transaction is one priced access (the profile's
  // register_access), counted where every transaction passes, decoded or
  // not: the interconnect, a PL block of the platform. The master that
  // issued it and the slave that answered it count the same transaction
  // again, so theirs cost nothing more (sim/power_decl.h).
  axi_interconnect_.stats().declare_power(
      {"platform", -1, {{"transfers", "register_access", ""}, {"decode_errors", "register_access", ""}}, ""});
  for (bus::RegisterFile* rf : register_files())
    rf->stats().declare_power(sim::unpriced_power(
        "its reads and writes are the interconnect's transactions, priced there (top.axi_interconnect)"));
  // A block of the register map without its slave would answer DECERR to
  // the firmware: a platform bug.
  for (const bus::BlockSpec* b : register_map()) {
    const int w = axi_interconnect_.decode(b->base);
    if (w < 0 || axi_interconnect_.windows()[static_cast<size_t>(w)].base != b->base)
      throw std::logic_error(std::string(name()) + ": no register file maps block " + b->name);
  }
}

void Davis346Zynq::end_of_elaboration() {
  if (axi_interconnect_.has_master()) {
    // Runs before the IP's own end_of_elaboration (SystemC calls it in
    // construction order, the top first), where its chains are made.
    if (edflow_) edflow_->status_read_by_bus();
    return;
  }
  auto& registry = sim::StatRegistry::instance();
  registry.remove(&axi_interconnect_.stats());
  for (bus::RegisterFile* rf : register_files()) registry.remove(&rf->stats());
}

}  // namespace edflow::davis
