// out 1 of eventStreamDuplicate (thesis Fig. 5.5, A.5 display mode): the
// events the display mode register sends to the VGA path (1 VGA, 2 both)
// go to EventStreamToConstantCntFrameStream. The register is the PS's: an
// event leaving the IPs at t is decided once the PS's horizon has passed t
// (the writes before t are then known), without waiting for the PS, so the
// tap never stalls the pipeline.
#pragma once
#include <deque>
#include <memory>

#include <nlohmann/json.hpp>

#include "models/pe/edflow_token.h"
#include "platforms/davis346zynq/pl/event_stream_to_frame.h"
#include "platforms/davis346zynq/pl/pl_registers.h"
#include "sim/local_clock.h"

namespace edflow::davis {

class VgaOutput {
 public:
  // ps: the writer of the display mode (nullptr: none, the reset mode jAER).
  VgaOutput(std::unique_ptr<EventStreamToConstantCntFrameStream> frames, const PlControlRegisters& regs,
            const sim::LocalClock* ps, int64_t frame_us);
  // An event leaving the IPs (the output packer's input) at t.
  void tap(const pe::EdflowToken& tok, sim::Tick t);
  // After the run: the rest, and the last frame.
  void finish();
  nlohmann::json report() const;

 private:
  struct Pending {
    Event ev;
    bool valid;
    int ofx, ofy;
    sim::Tick t;
  };
  void decide(sim::Tick horizon);
  bool to_vga(sim::Tick t) const;

  std::unique_ptr<EventStreamToConstantCntFrameStream> frames_;
  const PlControlRegisters& regs_;
  const sim::LocalClock* ps_;
  int64_t frame_us_;
  std::deque<Pending> pending_;
  uint64_t not_displayed_ = 0;  // events the display mode kept from the VGA path
};

}  // namespace edflow::davis
