// A DVS pixel array emulator: each pixel remembers the log intensity at its
// last event and emits an ON (OFF) event each time the log intensity rises
// (falls) by its contrast threshold, at the time the crossing happens with
// the log intensity interpolated linearly between two rendered frames. The
// model of ESIM (Rebecq et al., CoRL 2018) and v2e, reduced to what ABMOF
// sees: events, their timestamps and the motion behind them.
#pragma once
#include <cstdint>
#include <functional>
#include <span>

#include "synth/ground_truth.h"
#include "synth/scene.h"

namespace edflow::synth {

struct DvsParams {
  double contrast_on = 0.2;      // log-intensity step for an ON event
  double contrast_off = 0.2;     // for an OFF event
  double threshold_sigma = 0.0;  // per-pixel relative spread of both thresholds (fixed pattern)
  int64_t refractory_us = 100;   // a pixel emits nothing this long after an event
  double noise_rate_hz = 0.0;    // background-activity events per pixel per second
  int hot_pixels = 0;            // pixels that fire regardless of the scene
  double hot_pixel_rate_hz = 0;  // their event rate
  uint64_t seed = 1;             // every random choice derives from it
  double max_px_per_frame = 0.2; // frame step: no edge moves further between frames
  int64_t min_frame_dt_us = 1;   // bounds of the frame step
  int64_t max_frame_dt_us = 1000;
  double log_eps = 1e-3;         // log(I + eps): keeps the log finite in the dark
};

struct EmulatorStats {
  uint64_t frames = 0;
  uint64_t signal_events = 0;
  uint64_t noise_events = 0;
  uint64_t hot_pixel_events = 0;
  uint64_t refractory_suppressed = 0;  // crossings lost while the pixel was held in reset
};

// Receives the events of one frame step, sorted by time; called in time order.
using EventSink = std::function<void(std::span<const SynthEvent>)>;

// Runs the scene from t = 0 to its duration. Memory is one frame step's
// events plus per-pixel state, whatever the scene's length.
EmulatorStats emulate(const Scene& scene, const DvsParams& params, const EventSink& sink);

}  // namespace edflow::synth
