// What the estimator takes in: counts of actions per module over a span of
// simulated time (the Accelergy/Aladdin approach: energy = sum of action
// counts x energy per action). The platform fills it from its StatRegistry
// after a run (activity_from_stats) or per window from counter deltas
// (Activity::minus); tests and the calibration fill it from the model's
// per-event work formulas (operating_point.h).
#pragma once
#include <array>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "sim/power_decl.h"
#include "sim/stat_windows.h"

namespace edflow::power {

// One row of the profile's [energy_pj] table each.
enum class Action : size_t {
  BramRead,       // one 18 Kb primitive enabled for a read
  BramWrite,      // ... for a write
  BramClear,      // ... for a write of zeros (background/incremental clear)
  SadDsp,         // one |RB - TB| subtract done in a DSP48 (AddSub_DSP)
  SadLut,         // abs + accumulate of one difference in LUT adders
  Add16,          // one 16-bit add in LUTs (RowSummer: column SAD into block SAD)
  Compare,        // one comparison (StreakRanker 4-bit, FindStreamMin 16-bit)
  FifoPush,
  FifoPop,
  RegisterAccess, // one AXI4-Lite transaction through the interconnect
  UsbByte,        // payload byte out through the ULPI pins
  UsbPacket,      // per bulk packet overhead
  AerHandshake,   // one word on the sensor's AER bus (req/ack cycle)
  kCount
};
inline constexpr size_t kActions = static_cast<size_t>(Action::kCount);
const char* action_name(Action a);  // the profile key, e.g. "bram18k_read"

using ActionCounts = std::array<double, kActions>;

struct Activity {
  double seconds = 0;  // simulated time the counts span
  uint64_t events_in = 0;
  uint64_t flow_vectors = 0;
  // Module path ("aer", "sfast", "abmof.rw_slices", "usb", ...) -> counts.
  std::map<std::string, ActionCounts> modules;

  void add(const std::string& module, Action a, double n);
  double count(const std::string& module, Action a) const;
  double total(Action a) const;
  // Counts of *this minus an earlier snapshot (a window of a run).
  Activity minus(const Activity& earlier) const;
};

// Primitives one word access to each slice RAM enables (from the memory
// mapping, models/memory): scale 0/1/2 of ABMOF and SFAST's copy.
struct SliceAccessWidth {
  std::array<double, 8> abmof_scale{64, 15, 8, 8, 8, 8, 8, 8};
  double sfast = 8;
};

// What each statistics group's counters cost, by group path: the
// declarations the blocks made where they were built (sim/power_decl.h,
// sim::StatRegistry::power_declarations()).
using PowerDeclarations = std::map<std::string, sim::PowerDecl>;

// Reads the `stats` section of a report (sim::StatRegistry::to_json) by the
// groups' power declarations: each declared use adds its counter (times the
// primitives its RAM access enables) to the declared module's action. A
// group that counts power actions but declares no power, or a declaration
// naming an action or RAM the model does not know, is a std::logic_error
// naming the group (a model bug, never a silent zero).
Activity activity_from_stats(const nlohmann::json& stats, const PowerDeclarations& power,
                             double seconds, const SliceAccessWidth& width);

// The groups whose power-relevant counters (counters_read()) no declaration
// prices, with the counter: "top.x (pushes)". Empty when all are attributed.
std::vector<std::string> unattributed(const nlohmann::json& stats, const PowerDeclarations& power);

// The counter names a power declaration may use: what a timed run must
// bucket per window (sim::WindowSpec::names) for power over time, as it is
// set before the blocks (and their declarations) are built.
const std::set<std::string>& counters_read();

// The same mapping, window after window, over a timed run's counters
// bucketed by the simulated time of each action (sim/stat_windows.h).
class WindowedActivity {
 public:
  WindowedActivity(const sim::WindowedStats& stats, const SliceAccessWidth& width);
  // The counts of the next window (the first call: window 0), spanning
  // `seconds`; the last window also takes every later bucket (actions at the
  // run's very end).
  Activity next(double seconds, bool last);

 private:
  const sim::WindowedStats& stats_;
  SliceAccessWidth width_;
  uint64_t window_ = 0;
  std::vector<std::vector<size_t>> cursor_;  // per group, per counter: its next bucket
};

}  // namespace edflow::power
