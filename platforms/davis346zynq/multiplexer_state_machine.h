// The DAVIS controller's multiplexer state machine (thesis §5.3.3, Fig.
// 5.3): takes events from the DVS FIFO, stamps and packs them into 16-bit
// words (usb_word_format.h) and writes them into the USB FIFO, one word per
// cycle. It stops reading the DVS FIFO while the USB FIFO is above its
// programmable full level (usb.throttle_level), so a slow USB link backs up
// into the DVS FIFO, where the DVS state machine then drops events.
#pragma once
#include "models/bus/usb_types.h"
#include "platforms/davis346zynq/dvs_event.h"
#include "platforms/davis346zynq/platform_config.h"
#include "platforms/davis346zynq/usb_word_format.h"
#include "sim/pe.h"

namespace edflow::davis {

class MultiplexerStateMachine : public sim::Pe {
 public:
  SC_HAS_PROCESS(MultiplexerStateMachine);
  MultiplexerStateMachine(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
                          const UsbConfig& cfg, sim::TimedFifo<DvsEvent>& dvs_fifo,
                          sim::TimedFifo<bus::UsbWord>& usb_fifo);

  uint64_t words_dropped() const { return dropped_words_.value(); }

 private:
  void run();
  void wait_below_throttle();

  const UsbConfig& cfg_;
  sim::TimedFifo<DvsEvent>& in_;
  sim::TimedFifo<bus::UsbWord>& usb_;
  UsbWordPacker packer_;
  sim::Counter& words_;
  sim::Counter& dropped_words_;
  sim::Counter& throttled_;
};

}  // namespace edflow::davis
