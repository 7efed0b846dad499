// Initiator helpers: one 32-bit AXI4-Lite read or write as a TLM-2.0
// b_transport, with the caller's local-time offset as the delay. Used by
// the PS model, the socket bridge and the tests.
#pragma once
#include <cstdint>
#include <cstring>

#include <systemc>
#include <tlm>

#include "models/bus/access_time.h"

namespace edflow::bus {

struct AxiLiteResult {
  tlm::tlm_response_status status = tlm::TLM_INCOMPLETE_RESPONSE;
  uint32_t data = 0;
  bool ok() const { return status == tlm::TLM_OK_RESPONSE; }
};

// `delay` goes in as the initiator's offset from kernel time and comes out
// increased by what the transfer cost. With `at`, the access carries that
// absolute time (AccessTime) and *at comes out as the time it completed;
// `initiator` is the clock that moves with it (see access_time.h);
// `issued`, when the initiator started it (default: *at).
template <class Socket>
AxiLiteResult axi_lite_transfer(Socket& socket, bool is_write, uint64_t addr, uint32_t data,
                                sc_core::sc_time& delay, sim::Tick* at = nullptr,
                                sim::LocalClock* initiator = nullptr,
                                sim::Tick issued = sim::kNever) {
  tlm::tlm_generic_payload p;
  unsigned char buf[4];
  std::memcpy(buf, &data, 4);
  p.set_command(is_write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
  p.set_address(addr);
  p.set_data_ptr(buf);
  p.set_data_length(4);
  p.set_streaming_width(4);
  p.set_byte_enable_ptr(nullptr);
  p.set_dmi_allowed(false);
  p.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  AccessTime when;
  if (at) {
    when.t = *at;
    when.issued = issued == sim::kNever ? *at : issued;
    when.initiator = initiator;
    p.set_extension(&when);
  }
  socket->b_transport(p, delay);
  if (at) {
    *at = when.t;
    p.clear_extension(&when);  // on the stack: the payload must not free it
  }
  AxiLiteResult r;
  r.status = p.get_response_status();
  if (!is_write) std::memcpy(&r.data, buf, 4);
  return r;
}

template <class Socket>
AxiLiteResult axi_lite_read(Socket& socket, uint64_t addr, sc_core::sc_time& delay) {
  return axi_lite_transfer(socket, false, addr, 0, delay);
}

template <class Socket>
AxiLiteResult axi_lite_write(Socket& socket, uint64_t addr, uint32_t data, sc_core::sc_time& delay) {
  return axi_lite_transfer(socket, true, addr, data, delay);
}

}  // namespace edflow::bus
