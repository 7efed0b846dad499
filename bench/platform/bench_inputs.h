// The input files of the platform benchmark, written once into a work
// folder and reused while they are the size asked for (EVT 3.0: compact,
// and its reader is among the fastest, so reading does not dominate).
#pragma once
#include <cstdint>
#include <string>

namespace edflow::bench {

// A real recording repeated end to end until it holds at least `events`
// events; each copy starts 1 ms after the previous one ended.
std::string repeated_recording(const std::string& source, const std::string& dir, uint64_t events);

// A synthetic scene: 12 squares (side 6 % of the sensor height) drifting in
// fixed directions and wrapping round the sensor; every event lies on a
// leading (ON) or trailing (OFF) edge. The event rate is fixed (events per
// second of sensor time) and the scene's speed follows from it, so 1, 5 and
// 20 Meps are the same scene moving 1x, 5x and 20x as fast. Geometry and
// speed scale with the sensor, so every size sees the same scene content.
struct SyntheticSpec {
  double rate_eps = 1e6;
  uint16_t width = 346, height = 260;
  uint64_t events = 1'000'000;
  uint64_t seed = 7;
  // A larger sensor around the scene (0: the scene's own size): the same
  // events, centred, so a larger array is compared on identical content.
  uint16_t sensor_width = 0, sensor_height = 0;
};
std::string synthetic_stream(const SyntheticSpec& s, const std::string& dir);

}  // namespace edflow::bench
