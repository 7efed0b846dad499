// A block of a work trace's events (work_trace.h), decoded once and kept
// for several readers (the multi-lane pass, chain_retimer.h). for_each
// hands each item with its lost events in a buffer it reuses: they are
// copied here.
#pragma once
#include <cstddef>
#include <vector>

#include "retime/work_trace.h"

namespace edflow::retime {

class WorkBlock {
 public:
  // 2048: each reader then reloads its own state (FIFO rings, histograms)
  // once per 2048 events; 32 gave no gain over one pass each, 512 and 2048
  // +8-10 % (bench_retime BM_LanesDepths/8).
  static constexpr size_t kEvents = 2048;
  void add(const WorkItem& it) {
    items_.push_back(it);
    lost_at_.push_back(lost_.size());
    lost_.insert(lost_.end(), it.lost, it.lost + it.lost_n);
  }
  bool full() const { return items_.size() == kEvents; }
  // The items, their lost events in place.
  const std::vector<WorkItem>& items() {
    for (size_t e = 0; e < items_.size(); ++e) items_[e].lost = items_[e].lost_n ? lost_.data() + lost_at_[e] : nullptr;
    return items_;
  }
  void clear() {
    items_.clear();
    lost_.clear();
    lost_at_.clear();
  }

 private:
  std::vector<WorkItem> items_;
  std::vector<LostEvent> lost_;
  std::vector<size_t> lost_at_;
};

}  // namespace edflow::retime
