#include "platforms/davis346zynq/pl/usb_control_endpoint.h"

#include <fmt/format.h>

#include "platforms/davis346zynq/register_map.h"

namespace edflow::davis {

namespace {

// The register at an address, and whether the host may write it.
struct Decoded {
  std::string name;  // empty: no register there
  bool writable = false;
};

Decoded decode(uint32_t address) {
  for (const auto* b : register_map()) {
    if (address < b->base || address >= b->base + b->size) continue;
    for (const auto& r : b->registers)
      if (b->base + r.offset == address)
        return {std::string(b->name) + "." + r.name,
                r.access == bus::Access::RW || r.access == bus::Access::WO || r.access == bus::Access::WSC};
  }
  return {};
}

sim::Tick next_microframe(sim::Tick t) {
  return (t + bus::kUsbMicroframe - 1) / bus::kUsbMicroframe * bus::kUsbMicroframe;
}

}  // namespace

bus::UsbSetupPacket vendor_setup(const UsbControlRequest& r) {
  bus::UsbSetupPacket s;
  s.bm_request_type = r.write ? 0x40 : 0xC0;
  s.b_request = r.write ? kVendorWrite : kVendorRead;
  s.w_value = static_cast<uint16_t>(r.address & 0xFFFFu);
  s.w_index = static_cast<uint16_t>(r.address >> 16);
  s.w_length = 4;
  return s;
}

UsbControlEndpoint::UsbControlEndpoint(PsProcessor& ps, std::vector<UsbControlRequest> script,
                                       const UsbConfig& usb) {
  for (auto& r : script) {
    Transfer x;
    x.req = std::move(r);
    transfers_.push_back(std::move(x));
  }
  schedule(usb);
  ps.add_idle_hook([this](PsProcessor& p) { serve(p); });
  ps.add_wake_source([this] { return next_due(); });
}

// One transfer at a time on the control pipe, each stage in its microframe.
void UsbControlEndpoint::schedule(const UsbConfig& usb) {
  const sim::Tick stage = bus::kUsbMicroframe * static_cast<sim::Tick>(usb.control_stage_microframes.get());
  sim::Tick pipe_free = 0;
  for (auto& x : transfers_) {
    x.setup = vendor_setup(x.req);
    x.setup_at = next_microframe(std::max(x.req.at, pipe_free));
    x.data_at = x.setup_at + stage;
    x.status_at = x.data_at + stage;
    const Decoded d = decode(x.req.address);
    x.reg = d.name;
    if (d.name.empty()) x.stall_reason = fmt::format("no register at {:#010x}", x.req.address);
    else if (x.req.write && !d.writable) x.stall_reason = d.name + " is read-only";
    if (!x.stall_reason.empty()) {
      x.result = bus::UsbHandshake::Stall;
      x.access_due = x.done_at = x.data_at;
    } else {
      x.access_due = x.req.write ? x.status_at : x.data_at;
      x.done_at = x.status_at;
    }
    pipe_free = x.done_at;
  }
}

sim::Tick UsbControlEndpoint::next_due() const {
  return next_ < transfers_.size() ? transfers_[next_].access_due : sim::kNever;
}

void UsbControlEndpoint::serve(PsProcessor& ps) {
  while (next_ < transfers_.size() && transfers_[next_].access_due <= ps.local().now()) {
    Transfer& x = transfers_[next_++];
    x.served = true;
    if (x.result == bus::UsbHandshake::Stall) {  // answered by the device, no bus access
      x.accessed_at = x.done_at;
      continue;
    }
    bool ok = true;
    if (x.req.write) {
      x.data = x.req.value;
      ok = ps.write(x.req.address, x.data);
    } else {
      ok = ps.read(x.req.address, &x.data);
    }
    x.accessed_at = ps.local().now();
    // A busy PS delays the access, and with it the end of the transfer.
    x.done_at = std::max(x.done_at, x.accessed_at);
    if (!ok) {
      x.result = bus::UsbHandshake::Stall;
      x.stall_reason = "AXI4-Lite error response";
    }
  }
}

uint64_t UsbControlEndpoint::acked() const {
  uint64_t n = 0;
  for (auto& x : transfers_) n += x.served && x.result == bus::UsbHandshake::Ack;
  return n;
}

uint64_t UsbControlEndpoint::stalled() const {
  uint64_t n = 0;
  for (auto& x : transfers_) n += x.served && x.result == bus::UsbHandshake::Stall;
  return n;
}

nlohmann::json UsbControlEndpoint::report() const {
  nlohmann::json j;
  j["acked"] = acked();
  j["stalled"] = stalled();
  j["not_reached"] = transfers_.size() - next_;  // the run ended first
  auto& list = j["transfers"] = nlohmann::json::array();
  for (auto& x : transfers_) {
    nlohmann::json t{{"line", x.req.line},
                     {"text", x.req.text},
                     {"request", x.req.write ? "write" : "read"},
                     {"setup", {{"bmRequestType", x.setup.bm_request_type},
                                {"bRequest", x.setup.b_request},
                                {"wValue", x.setup.w_value},
                                {"wIndex", x.setup.w_index},
                                {"wLength", x.setup.w_length}}},
                     {"address", fmt::format("{:#010x}", x.req.address)},
                     {"register", x.reg.empty() ? nlohmann::json(nullptr) : nlohmann::json(x.reg)},
                     {"setup_us", static_cast<double>(x.setup_at) / sim::kPsPerUs}};
    if (x.served) {
      t["handshake"] = bus::to_string(x.result);
      t["completed_us"] = static_cast<double>(x.done_at) / sim::kPsPerUs;
      if (x.result == bus::UsbHandshake::Stall) t["stall_reason"] = x.stall_reason;
      else t["value"] = x.data;
    } else {
      t["handshake"] = nullptr;  // not reached before the end of the run
    }
    list.push_back(std::move(t));
  }
  return j;
}

}  // namespace edflow::davis
