#include "platforms/davis346zynq/pl/vga_output.h"

namespace edflow::davis {

VgaOutput::VgaOutput(std::unique_ptr<EventStreamToConstantCntFrameStream> frames,
                     const PlControlRegisters& regs, const sim::LocalClock* ps, int64_t frame_us)
    : frames_(std::move(frames)), regs_(regs), ps_(ps), frame_us_(frame_us) {}

// The display mode the duplicate sees at t: the last PS write before t.
bool VgaOutput::to_vga(sim::Tick t) const {
  uint32_t mode = kDisplayJaer;
  for (auto& [when, v] : regs_.display_history) {
    if (when >= t) break;
    mode = v;
  }
  mode &= 3u;
  return mode == kDisplayVga || mode == kDisplayMixed;
}

void VgaOutput::decide(sim::Tick horizon) {
  while (!pending_.empty() && pending_.front().t < horizon) {
    const Pending& p = pending_.front();
    if (to_vga(p.t)) frames_->add(p.ev, p.valid, p.ofx, p.ofy);
    else ++not_displayed_;
    pending_.pop_front();
  }
}

void VgaOutput::tap(const pe::EdflowToken& tok, sim::Tick t) {
  pending_.push_back({tok.e.ev, tok.result.valid, tok.result.ofx, tok.result.ofy, t});
  decide(ps_ ? ps_->horizon() : sim::kNever);
}

void VgaOutput::finish() {
  decide(sim::kNever);
  frames_->finish();
}

nlohmann::json VgaOutput::report() const {
  return {{"frames", frames_->frames()},
          {"events", frames_->events()},
          {"events_not_displayed", not_displayed_},
          {"frame_us", frame_us_},
          {"modelled", "EventStreamToConstantCntFrameStream only (frames as PNG); the VDMA, video "
                       "timing controller and VGA DAC are not modelled"}};
}

}  // namespace edflow::davis
