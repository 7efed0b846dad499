#include "models/bus/register_file.h"

#include "models/bus/access_time.h"

#include <cstring>
#include <stdexcept>

namespace edflow::bus {

uint32_t Register::read(sim::Tick t) {
  if (spec_.access == Access::WO || spec_.access == Access::WSC) return 0;
  const uint32_t v = read_hook_ ? read_hook_(t) : value_;
  if (spec_.access == Access::ROC && !read_hook_) value_ = 0;
  return v;
}

bool Register::write(uint32_t v, uint32_t strobe_mask, sim::Tick t) {
  if (spec_.access == Access::RO || spec_.access == Access::ROC) return false;
  uint32_t merged = value_;
  for (int b = 0; b < 4; ++b)
    if (strobe_mask & (1u << b)) {
      const uint32_t m = 0xFFu << (8 * b);
      merged = (merged & ~m) | (v & m);
    }
  value_ = merged;
  if (write_hook_) write_hook_(merged, t);
  // Self-clearing: the action was started, the bit reads back 0.
  if (spec_.access == Access::WSC) value_ = 0;
  return true;
}

RegisterFile::RegisterFile(const sc_core::sc_module_name& name, const BlockSpec& spec,
                           const sim::ClockDomain& clk, uint32_t access_cycles)
    : sc_module(name),
      in("in"),
      spec_(spec),
      clk_(clk),
      access_cycles_(access_cycles),
      stats_(this->name(), &access_time_),
      reads_(stats_.counter("reads", "accesses", "AXI4-Lite reads answered")),
      writes_(stats_.counter("writes", "accesses", "AXI4-Lite writes taken")),
      ignored_writes_(stats_.counter("ignored_writes", "accesses",
                                     "writes to read-only registers (answered OKAY, no effect)")),
      reserved_accesses_(stats_.counter("reserved_accesses", "accesses",
                                        "accesses to reserved offsets (read 0, writes ignored)")),
      errors_(stats_.counter("errors", "accesses", "accesses answered with an error response")) {
  check_block_spec(spec_);
  regs_.reserve(spec_.registers.size());
  for (auto& r : spec_.registers) {
    by_offset_[r.offset] = regs_.size();
    regs_.emplace_back(r);
  }
  in.register_b_transport(this, &RegisterFile::b_transport);
}

Register& RegisterFile::reg(const std::string& name) {
  for (auto& r : regs_)
    if (name == r.spec().name) return r;
  throw std::logic_error(std::string(this->name()) + ": no register named " + name);
}

tlm::tlm_response_status RegisterFile::access(bool is_write, uint32_t offset, uint32_t* data,
                                              sim::Tick t, uint32_t strobe_mask, sim::Tick issued) {
  access_time_ = t;
  issued_ = issued == sim::kNever ? t : issued;
  if (offset % 4 != 0 || offset >= spec_.size) {
    ++errors_;
    return tlm::TLM_ADDRESS_ERROR_RESPONSE;
  }
  auto it = by_offset_.find(offset);
  if (it == by_offset_.end()) {
    ++reserved_accesses_;
    if (!is_write) *data = 0;
    return tlm::TLM_OK_RESPONSE;
  }
  Register& r = regs_[it->second];
  if (is_write) {
    ++writes_;
    if (!r.write(*data, strobe_mask, t)) ++ignored_writes_;
  } else {
    ++reads_;
    *data = r.read(t);
  }
  return tlm::TLM_OK_RESPONSE;
}

void RegisterFile::b_transport(tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
  // AXI4-Lite moves exactly one 32-bit word per transfer.
  if (p.get_data_length() != 4 || p.get_streaming_width() < 4) {
    ++errors_;
    p.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  uint32_t mask = 0xF;
  if (p.get_byte_enable_ptr()) {
    mask = 0;
    const unsigned char* be = p.get_byte_enable_ptr();
    const unsigned len = p.get_byte_enable_length();
    for (unsigned b = 0; b < 4; ++b)
      if (len && be[b % len] == TLM_BYTE_ENABLED) mask |= 1u << b;
  }
  // The handshake first: the access takes effect at its end.
  const sim::Tick t = access_start(p, delay) + clk_.cycles(access_cycles_);
  const sim::Tick issued = access_issued(p, delay);
  add_access_cost(p, delay, clk_.cycles(access_cycles_));
  uint32_t word = 0;
  const bool is_write = p.is_write();
  if (is_write) std::memcpy(&word, p.get_data_ptr(), 4);
  const auto offset = static_cast<uint32_t>(p.get_address());
  const auto status = p.get_address() > 0xFFFFFFFFull
                          ? tlm::TLM_ADDRESS_ERROR_RESPONSE
                          : access(is_write, offset, &word, t, mask, issued);
  if (!is_write && status == tlm::TLM_OK_RESPONSE) std::memcpy(p.get_data_ptr(), &word, 4);
  p.set_response_status(status);
}

}  // namespace edflow::bus
