#include "models/bus/axi_lite_interconnect.h"

#include <stdexcept>

#include <fmt/format.h>

#include "models/bus/access_time.h"

namespace edflow::bus {

AxiLiteInterconnect::AxiLiteInterconnect(const sc_core::sc_module_name& name,
                                         const sim::ClockDomain& clk, uint32_t decode_cycles)
    : sc_module(name),
      in("in"),
      out("out"),
      clk_(clk),
      decode_cycles_(decode_cycles),
      stats_(this->name(), &access_time_),
      transfers_(stats_.counter("transfers", "accesses", "transfers that reached a slave")),
      decode_errors_(stats_.counter("decode_errors", "accesses",
                                    "transfers to unmapped addresses (DECERR)")) {
  in.register_b_transport(this, &AxiLiteInterconnect::b_transport);
}

void AxiLiteInterconnect::map(RegisterFile& slave, uint64_t base, uint64_t size) {
  if (size == 0) throw std::logic_error(fmt::format("{}: empty window for {}", name(), slave.name()));
  for (auto& w : windows_)
    if (base < w.base + w.size && w.base < base + size)
      throw std::logic_error(fmt::format("{}: window {:#x}+{:#x} of {} overlaps {} at {:#x}", name(),
                                         base, size, slave.name(), w.target, w.base));
  out.bind(slave.in);
  windows_.push_back({slave.name(), base, size});
}

int AxiLiteInterconnect::decode(uint64_t addr) const {
  for (size_t i = 0; i < windows_.size(); ++i)
    if (addr >= windows_[i].base && addr - windows_[i].base < windows_[i].size)
      return static_cast<int>(i);
  return -1;
}

void AxiLiteInterconnect::b_transport(tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
  access_time_ = access_start(p, delay);
  add_access_cost(p, delay, clk_.cycles(decode_cycles_));
  const uint64_t addr = p.get_address();
  const int i = decode(addr);
  if (i < 0) {
    ++decode_errors_;
    p.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  ++transfers_;
  const auto& w = windows_[static_cast<size_t>(i)];
  p.set_address(addr - w.base);
  out[i]->b_transport(p, delay);
  p.set_address(addr);  // the initiator sees its own address again
}

}  // namespace edflow::bus
