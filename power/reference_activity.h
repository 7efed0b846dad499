// Activity of an untimed reference run: each event's SfastWork/AbmofWork
// (reference/) turned into the estimator's actions, the way the timed PEs'
// counters are (activity.cpp). Lets `golden`-style runs and tests estimate
// power without the SystemC platform.
#pragma once
#include "models/memory/multiscale_slice_memory.h"
#include "power/activity.h"
#include "reference/edflow_reference.h"

namespace edflow::power {

class ReferenceActivity {
 public:
  ReferenceActivity(const memory::MultiscaleSliceMemory& mem, int sfast_ring = 12);
  void add(const ref::EdflowRow& row);
  // The counts so far, spanning `seconds` of event time.
  Activity activity(double seconds) const;

 private:
  SliceAccessWidth width_;
  int ring_;
  Activity a_;
};

}  // namespace edflow::power
