// Endpoint 0 of the DAVIS346Zynq's USB device with the vendor requests the
// thesis adds to it (§5.3.5: "we thus add the vendor request support for
// the endpoint 0"): the host reads and writes the PL's configuration and
// status registers with control transfers (thesis A.4, Fig. A.11: setup,
// data, status stages).
//
// Requests (assumption: the thesis gives no codes): bmRequestType 0x40
// (vendor, host to device) with bRequest kVendorWrite for a write, 0xC0
// with kVendorRead for a read; wIndex:wValue the 32-bit AXI address,
// wLength 4, the 32-bit value in the data stage (little endian).
//
// Timing: the host starts a transfer at the first microframe (125 us) at
// or after its script time, one at a time; each further stage comes
// usb.control_stage_microframes later. A read takes the register at the
// data stage, a write reaches it at the status stage: it takes effect when
// the transfer completes. A request for an address that holds no register
// of the register map (register_map.h), or a write to a read-only one, is answered STALL in
// the data stage (no bus access); an AXI error response also ends in STALL.
//
// The accesses go through the PS's AXI4-Lite master port at the PS's idle
// points (as the socket bridge does, so the PS clock stays the single
// writer and reader of the PL's timed registers); the PS wakes for each.
// Limitation: as built the USB controller is a PL master of its own; here
// an access waits while the firmware is busy (at most one playback packet)
// and pays the PS-to-PL latency (ps.axi_latency_ns).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/bus/usb_types.h"
#include "platforms/davis346zynq/platform_config.h"
#include "platforms/davis346zynq/ps/ps_processor.h"
#include "platforms/davis346zynq/host/usb_control_script.h"

namespace edflow::davis {

inline constexpr uint8_t kVendorWrite = 0xB0;
inline constexpr uint8_t kVendorRead = 0xB1;

// The setup packet of a scripted request.
bus::UsbSetupPacket vendor_setup(const UsbControlRequest& r);

class UsbControlEndpoint {
 public:
  UsbControlEndpoint(PsProcessor& ps, std::vector<UsbControlRequest> script, const UsbConfig& usb);

  uint64_t acked() const;
  uint64_t stalled() const;
  nlohmann::json report() const;

 private:
  struct Transfer {
    UsbControlRequest req;
    bus::UsbSetupPacket setup;
    sim::Tick setup_at = 0, data_at = 0, status_at = 0;
    sim::Tick access_due = 0;    // when the device accesses the register
    sim::Tick accessed_at = 0;   // when that access completed on the bus
    sim::Tick done_at = 0;       // end of the transfer (status stage, or the STALL)
    std::string reg;             // block.register, empty if none
    std::string stall_reason;
    bus::UsbHandshake result = bus::UsbHandshake::Ack;
    uint32_t data = 0;           // value written or read
    bool served = false;
  };
  void schedule(const UsbConfig& usb);
  void serve(PsProcessor& ps);
  sim::Tick next_due() const;

  std::vector<Transfer> transfers_;
  size_t next_ = 0;
};

}  // namespace edflow::davis
