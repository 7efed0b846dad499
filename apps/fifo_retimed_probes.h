// The re-timed probes of `edflow-vp fifo-size`: each probe's --set values
// re-timed in-process over the work traces the as-built runs recorded (one
// per recording), on --jobs threads, instead of a full run. A probe that
// sets a parameter the re-timer does not cover, or whose re-timing changes
// the function (a drop or skip the recorded run did not have), is left to a
// full run, with the reason.
#pragma once
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "apps/fifo_search.h"
#include "retime/work_trace.h"

namespace edflow::app {

// What re-timing one probe on every recording gave: its figures, or why a
// full run must answer it (not covered: nothing to say; flagged).
struct Retiming {
  bool covered = false;
  std::vector<Figures> figures;  // one per recording, all re-timed
  std::string fell_back;         // the change the re-timer flagged
  std::exception_ptr error;
};

class RetimedProbes {
 public:
  // labels: how the recordings are named in messages, one per trace.
  explicit RetimedProbes(std::vector<std::string> labels) : labels_(std::move(labels)) {}

  // Loads the traces (one per recording); false, with off() saying why,
  // when one cannot be read: every probe is then a full run.
  bool load(const std::vector<std::filesystem::path>& traces);
  void turn_off(const std::string& why);
  const std::string& off() const { return off_; }  // "" when on

  // Every probe (its --set values) re-timed, `jobs` at a time; in the
  // probes' order. Empty figures and not covered for all when off.
  std::vector<Retiming> retime(const std::vector<std::vector<std::string>>& sets, size_t jobs);
  double wall_s() const { return wall_s_; }  // spent re-timing, all rounds

 private:
  Retiming retime_one(const std::vector<std::string>& sets) const;

  std::vector<std::string> labels_;
  std::vector<std::unique_ptr<retime::WorkTrace>> traces_;  // per recording; empty: no re-timing
  std::string off_;
  double wall_s_ = 0;
};

}  // namespace edflow::app
