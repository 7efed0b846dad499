// --series FILE: per window of simulated time, each FIFO's occupancy (max
// and time-weighted mean), each PE's items and throughput, and the count
// of every drop, skip, rotation and register write by place; as CSV in
// long form (t_start_us,t_end_us,block,series,value: one row per nonzero
// figure, for pandas' pivot) and as arrays in the report's "series". Built
// from the trace hub's reports, which arrive per FIFO and per PE in time
// order, so each is added as it comes.
#pragma once
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/trace_hub.h"

namespace edflow::sim {

class SeriesTrace final : public TraceSink {
 public:
  static constexpr uint64_t kMaxWindows = 100000;
  SeriesTrace(std::string csv_path, Tick window);

  void item(const Pe& pe, Tick start, Tick busy_end, Tick stall, const char* kind,
            uint64_t index) override;
  void level(const FifoBase& f, Tick t, size_t level) override;
  void instant(std::string_view place, const char* what, Tick t, uint64_t index) override;
  void value(std::string_view, Tick, uint64_t) override {}
  void finish(Tick end) override;
  // The report's "series" section (after finish).
  nlohmann::json to_json() const;

 private:
  struct Fifo {
    Tick last_t = 0;
    size_t level = 0;
    std::vector<size_t> max;
    std::vector<long double> level_time;  // sum of level x duration per window
  };
  uint64_t window_of(Tick t);   // grows the series to hold t's window
  void hold(Fifo& f, Tick until);  // f's level from its last change until `until`
  std::string csv_;
  Tick window_;
  uint64_t windows_ = 0;
  bool truncated_ = false;
  bool done_ = false;
  std::map<std::string, Fifo> fifos_;
  std::map<std::string, std::vector<uint64_t>> items_;     // PE -> items started per window
  std::map<std::string, std::vector<uint64_t>> instants_;  // "place what" -> count per window
};

}  // namespace edflow::sim
