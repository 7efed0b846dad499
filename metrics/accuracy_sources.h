// Where `edflow-vp accuracy` gets its flow and its truth: the events file
// (any format io/ reads), ground truth per event (synth's NAME.gt.csv) or
// from the IMU (the input's own IMU stream or an IMU CSV), and the flow
// from the untimed reference (FlowRun) or from what a camera delivered
// (the timed run's rows, the host's flow file: DeliveredFlow).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "io/event_stream.h"
#include "metrics/delivered_flow.h"
#include "metrics/flow_run.h"
#include "metrics/imu_flow.h"

namespace edflow::metrics {

struct AccuracySource {
  std::string input;           // the events
  io::ReaderOptions reader;    // chip, sensor size, IMU full scale
  std::string gt;              // "" none, "imu", or a per-event ground-truth file
  std::string imu_csv;         // --gt imu: the gyro from this CSV (io/imu_csv.h) instead of the input
  std::vector<std::string> imu_sets;  // imu.* parameters over the camera's defaults
  bool relative_time = false;  // times relative to the input's first event (as golden and run)
  bool signal_only = false;    // per-event truth: score only the scene's own events
  bool imu_gt() const { return gt == "imu"; }
};

// What the input is: format and sensor; when the scoring needs them (IMU
// truth, relative time, a host file: for_host) its first event's time and
// count, from one pass; and for --gt imu the IMU field on the scoring's
// time base.
struct SourceInfo {
  io::StreamInfo stream;
  int64_t first_t_us = 0;
  uint64_t events = 0;  // 0 when not counted
  uint64_t imu_samples = 0;
  ImuCameraConfig camera;  // with the defaults of the input's format and imu_sets
  std::unique_ptr<ImuFlowField> imu;
};
SourceInfo inspect_source(const AccuracySource& src, bool for_host);

// The events (and their per-event truth) through the reference.
void score_reference(const AccuracySource& src, const SourceInfo& info, FlowRun& run);
// The timed run's rows (`run --rows` on src.input): events without a row
// were lost in the camera.
void score_rows(const AccuracySource& src, const SourceInfo& info, const std::string& rows, DeliveredFlow& out);
// The host's flow file (`run --host-flow`): its times are relative to the
// input's first event; events it lacks were lost on the way. Per-event
// truth files cannot be matched to it: IMU truth only.
void score_host(const AccuracySource& src, const SourceInfo& info, const std::string& host, DeliveredFlow& out);

}  // namespace edflow::metrics
