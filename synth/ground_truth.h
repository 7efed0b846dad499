// Per-event ground truth of a synthetic stream: for every event, in the
// events file's order, the true velocity at that pixel and time and why the
// event exists (scene motion, background noise, hot pixel). Written and read
// streaming, so any scene length fits in constant memory.
#pragma once
#include <cstdint>
#include <fstream>
#include <span>
#include <string>

#include "common/event.h"
#include "common/output_file.h"

namespace edflow::synth {

enum class EventKind : uint8_t { Signal = 0, Noise = 1, HotPixel = 2 };

struct SynthEvent {
  Event ev;
  float vx_pps = 0;  // true velocity of the scene at (x, y, t)
  float vy_pps = 0;
  EventKind kind = EventKind::Signal;
};

// CSV, one row per event: t_us,x,y,p,vx_pps,vy_pps,kind. The event columns
// repeat the events file so a reader can prove the two are aligned. Written
// whole or not at all: close() puts it in place (common/output_file.h).
class GroundTruthWriter {
 public:
  explicit GroundTruthWriter(const std::string& path);
  void write(std::span<const SynthEvent> events);
  void close();

 private:
  output::OutputFile out_;
};

class GroundTruthReader {
 public:
  explicit GroundTruthReader(const std::string& path);
  // Next row; false at the end. Throws std::runtime_error with the line
  // number on a malformed row.
  bool next(SynthEvent& out);
  uint64_t line() const { return line_; }

 private:
  std::string path_;
  std::ifstream in_;
  uint64_t line_ = 0;
};

// The ground-truth file that goes with an events file: out.aedat -> out.gt.csv.
std::string ground_truth_path_for(const std::string& events_path);

}  // namespace edflow::synth
