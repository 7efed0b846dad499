// The device side of a USB 2.0 high-speed bulk IN endpoint (EP 0x82, thesis
// Fig. 5.7): it drains the USB FIFO word by word through the ULPI and ends
// a packet when the FIFO is empty or the packet is at its size limit (as
// built: 1024 bytes). Each word costs 2 bytes at the sustained bandwidth;
// each packet adds a fixed protocol overhead. Packets above the USB 2.0
// high-speed bulk limit of 512 bytes are reported as a finding.
#pragma once
#include <vector>

#include "common/finding.h"
#include "models/bus/usb_link_timing.h"
#include "models/bus/usb_types.h"
#include "sim/pe.h"

namespace edflow::bus {

class UsbBulkLink : public sim::Pe {
 public:
  SC_HAS_PROCESS(UsbBulkLink);
  UsbBulkLink(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
              const UsbLinkTiming& timing, sim::TimedFifo<UsbWord>& fifo, UsbHost& host,
              FindingSink findings);

  uint64_t packets() const { return packets_.value(); }
  uint64_t bytes() const { return bytes_.value(); }

 private:
  void run();
  // The first `words` of packet_ to the host: the link's outputs, each
  // word's latency from its accept to the packet's arrival.
  void end_packet(size_t words);

  UsbLinkTiming timing_;
  sim::TimedFifo<UsbWord>& fifo_;
  UsbHost& host_;
  FindingSink findings_;
  sim::Tick ps_per_byte_;
  std::vector<UsbWord> packet_;  // max_packet_bytes / 2 words, filled from the start
  std::vector<sim::Tick> accepted_;  // when each of packet_'s words was accepted
  sim::Counter& packets_;
  sim::Counter& bytes_;
  sim::Counter& oversize_;
  sim::Distribution& packet_bytes_;
};

}  // namespace edflow::bus
