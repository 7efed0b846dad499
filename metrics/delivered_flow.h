// Scoring what the camera delivered instead of what the reference computes:
//  - the timed run's per-event rows (`edflow-vp run --rows`, the golden
//    layout i,sfast_corner,abmof_word,...): an input event without a row
//    was lost inside the camera (dropped before the output packer), and an
//    event with empty ABMOF columns was dropped by SFAST's filter mode;
//  - the host's flow file (`edflow-vp run --host-flow`, layout in
//    docs/accuracy.md): t_us,x,y,p,abmof_word for every event the host
//    received, the word empty when its result word did not arrive. The
//    SFAST flag is not on the wire (the camera sends the 11-bit ABMOF word
//    only), so the share of events processed is not known there.
// Slices come from the words' rotation marks, as in flow_scoring.h.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "io/line_source.h"
#include "metrics/flow_scoring.h"

namespace edflow::metrics {

class DeliveredFlow : public FlowScoring {
 public:
  using FlowScoring::FlowScoring;
  // An event that reached ABMOF with its result word; corner: SFAST's flag
  // when the source has it.
  void delivered(const Event& e, std::optional<bool> corner, uint16_t word, std::optional<synth::Velocity> gt);
  // An event lost on the way (counts for the density's base only).
  void lost(const Event& e) {
    on_lost(e);
    ++lost_;
  }
  uint64_t lost_events() const { return lost_; }
  uint64_t delivered_events() const { return delivered_; }
  bool corners_known() const { return corners_known_; }

 private:
  uint64_t lost_ = 0, delivered_ = 0;
  bool corners_known_ = true;
};

// One row of `run --rows`: the event's index in the input and its result;
// word empty (nullopt) when SFAST's filter mode dropped the event.
struct DeliveredRow {
  uint64_t index = 0;
  bool corner = false;
  std::optional<uint16_t> word;
};

// Reads a rows file one row at a time; throws FormatError naming the line.
class RowsFile {
 public:
  explicit RowsFile(const std::string& path);
  bool next(DeliveredRow& out);

 private:
  io::LineSource src_;
  std::optional<uint64_t> last_;
};

// One row of the host's flow file.
struct HostRow {
  Event ev;
  std::optional<uint16_t> word;  // nullopt: no result word arrived for it
};

inline constexpr const char* kHostFlowHeader = "t_us,x,y,p,abmof_word\n";

class HostFlowFile {
 public:
  explicit HostFlowFile(const std::string& path);
  bool next(HostRow& out);

 private:
  io::LineSource src_;
};

}  // namespace edflow::metrics
