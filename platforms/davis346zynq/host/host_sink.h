// The host PC at the far end of the USB cable: decodes the words of each
// bulk packet back into events (and EDFLOW results), measures end-to-end
// latency from the sensor to the host, and optionally writes what arrived
// to an event file.
#pragma once
#include <cstdio>
#include <memory>
#include <vector>

#include "io/event_stream.h"
#include "models/bus/usb_types.h"
#include "platforms/davis346zynq/pl/usb_word_format.h"
#include "sim/stats.h"

namespace edflow::davis {

class HostSink : public bus::UsbHost {
 public:
  HostSink(const std::string& path, std::unique_ptr<io::EventWriter> writer);
  ~HostSink() override;
  void on_packet(std::span<const bus::UsbWord> words, sim::Tick arrival) override;
  void close();
  // Also write every event with the result word that followed it to f
  // (`run --host-flow`, metrics/delivered_flow.h's layout); f stays the
  // caller's to close.
  void record_flow(std::FILE* f);

  uint64_t events() const { return events_.value(); }
  const sim::Distribution& latency() const { return latency_; }

 private:
  void flush();
  void flow_row();
  sim::StatGroup stats_;
  sim::Counter& events_;
  sim::Counter& results_;
  sim::Counter& packets_;
  sim::Distribution& latency_;
  UsbWordDecoder decoder_;
  std::unique_ptr<io::EventWriter> writer_;
  std::vector<Event> pending_;
  std::FILE* flow_ = nullptr;
  bool flow_pending_ = false;  // flow_event_ waits for its result word
  Event flow_event_;
  int flow_word_ = -1;
};

}  // namespace edflow::davis
