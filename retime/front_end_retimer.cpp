#include "retime/front_end_retimer.h"

#include <stdexcept>

namespace edflow::retime {

using nlohmann::json;
using sim::Tick;

namespace {

constexpr const char* kAer = kAerFifo;
constexpr const char* kSensor = "top.sensor";
constexpr const char* kDvsSm = "top.davis_controller.dvs_state_machine";
constexpr const char* kMux = "top.davis_controller.multiplexer";

}  // namespace

// The platform's FIFOs (davis346zynq.cpp, davis_controller.cpp): latency
// and free latency of one PL cycle.
FrontEnd::FrontEnd(const WorkTrace& t, const davis::AerConfig& aer, size_t throttle, Tick period)
    : t_(t),
      period_(period),
      cycles_(davis::AerCycles::of(aer)),
      full_level_(davis::dvs_fifo_full_level(static_cast<size_t>(aer.dvs_fifo_depth.get()), aer)),
      throttle_(throttle),
      aer_(static_cast<size_t>(aer.sensor_backlog.get()), period_, period_),
      dvs_fifo_(static_cast<size_t>(aer.dvs_fifo_depth.get()), period_, period_),
      sensor_(static_cast<double>(period_)),
      dvs_sm_(static_cast<double>(period_)),
      mux_(static_cast<double>(period_)) {}

bool FrontEnd::change(uint64_t index, const std::string& place, const std::string& why) {
  changed_ = Change{index, index, place, why};
  return false;
}

// SensorReplay::run: the event starts at its sensor time (or when the
// replay is ready) and is offered to the backlog at once (try_push): lost
// if the slot it needs is not free by then, else an output.
bool FrontEnd::sensor(Tick born) {
  sensor_.begin(std::max(born, sensor_.ready()));
  const Tick a = sensor_.want(0);
  const bool room = aer_.q.slot_free_from(a) <= a;
  if (room) {
    const Tick w = std::max(a, aer_.q.last_push());
    aer_.write(w);
    sensor_.output_at(w, a);
  } else {
    ++aer_.rejected;
  }
  sensor_.retire(0);
  return room;
}

// DvsStateMachine::run: the request is read, costs its handshake's cycles,
// and is skipped if the DVS FIFO is at its full level when it is seen
// (TimedFifo::at_least_at_writer; every earlier event was read already).
bool FrontEnd::dvs(uint64_t index, uint8_t handshake) {
  const Tick r = aer_.read(dvs_sm_.ready());
  dvs_sm_.begin(r);
  const auto h = static_cast<davis::AerHandshake>(handshake);
  const uint64_t c = cycles_.cycles(h);
  ++col_words_;
  if (h == davis::AerHandshake::new_row) ++row_words_;
  const Tick t = std::max(r, dvs_fifo_.q.last_push());
  const bool full = dvs_fifo_.q.unread() < full_level_ ? dvs_fifo_.q.at_least_without_more_reads(full_level_, t)
                                                       : dvs_fifo_.q.level_at(t) >= full_level_;
  if (full) {
    ++dvs_dropped_;
    first_dvs_drop_.note(r, index);
  } else {
    const Tick want = dvs_sm_.want(period_ * c);
    dvs_sm_.emitted(want, dvs_fifo_.write_blocking(want));
  }
  dvs_sm_.retire(period_ * c);
  return !full;
}

bool FrontEnd::lost(const LostEvent& l) {
  if (l.index != next_index_)
    return change(l.index, kSensor, "the trace's lost events skip input event " + std::to_string(next_index_));
  ++next_index_;
  if (sensor(l.born)) {
    if (l.at_sensor) return change(l.index, kAer, "lost at the sensor in the recorded run, it would now pass");
    if (dvs(l.index, l.handshake))
      return change(l.index, kDvsFifo, "skipped by the DVS state machine in the recorded run, it would now pass");
    return true;
  }
  ++sensor_lost_;
  first_sensor_loss_.note(sensor_.want(0), l.index);
  if (!l.at_sensor) return change(l.index, kAer, "the AER backlog would be full: lost at the sensor, not in the "
                                                 "recorded run");
  return true;
}

std::optional<Tick> FrontEnd::event(const WorkItem& it, Fifo& ip_input) {
  for (uint32_t k = 0; k < it.lost_n; ++k)
    if (!lost(it.lost[k])) return std::nullopt;
  if (it.index != next_index_) {
    change(it.index, kSensor, "the trace skips input event " + std::to_string(next_index_));
    return std::nullopt;
  }
  ++next_index_;
  if (!sensor(it.born)) {
    ++sensor_lost_;
    change(it.index, kAer, "the AER backlog would be full: lost at the sensor, not in the recorded run");
    return std::nullopt;
  }
  if (!dvs(it.index, it.handshake)) {
    change(it.index, kDvsFifo, "the DVS FIFO would be at its full level: skipped, not in the recorded run");
    return std::nullopt;
  }
  // MultiplexerStateMachine::run: pause on the IP input's full flag, take
  // the event, write it one cycle later.
  last_pause(ip_input);
  const Tick r = dvs_fifo_.read(mux_.ready());
  mux_.begin(r);
  const Tick want = mux_.want(period_);
  const Tick w = ip_input.write_blocking(want);
  mux_.emitted(want, w);
  mux_.retire(period_);
  ++live_;
  return w;
}

// MultiplexerStateMachine::pause_until_level_at_most (TimedFifo::
// when_level_at_most): every earlier item of ip_input was read already.
void FrontEnd::last_pause(const Fifo& ip_input) {
  const Tick start = std::max(mux_.ready(), ip_input.q.last_push());
  const Tick go = ip_input.q.level_at_most_from(throttle_, start);
  throttled_ += go - mux_.ready();
  mux_.advance_to(go);
}

bool FrontEnd::finish() {
  for (const LostEvent& l : t_.lost_after())
    if (!lost(l)) return false;
  return true;
}

Tick FrontEnd::last_time() const {
  return std::max({aer_.q.last_push(), aer_.q.last_pop(), dvs_fifo_.q.last_push(), dvs_fifo_.q.last_pop()});
}

void FrontEnd::report(json& r, Tick end) {
  r["fifos"][kAer] = aer_.report(end, aer_.writer_blocked, kSensor, kDvsSm);
  r["fifos"][kDvsFifo] = dvs_fifo_.report(end, dvs_fifo_.writer_blocked, kDvsSm, kMux);
  r["pes"][kSensor] = sensor_.report(end);
  r["pes"][kDvsSm] = dvs_sm_.report(end);
  r["pes"][kMux] = mux_.report(end);
  r["stats"][kSensor]["dropped_backlog_full"] = sensor_lost_;
  r["stats"][kDvsSm]["dropped_fifo_full"] = dvs_dropped_;
  r["stats"][kDvsSm]["row_words"] = row_words_;
  r["stats"][kDvsSm]["col_words"] = col_words_;
  r["stats"][kMux]["throttled_time"] = throttled_;
  r["stats"][kMux]["live_events"] = live_;
  for (json& d : r["drops"]) {
    if (d.at("place") == kSensor) d["count"] = sensor_lost_, d["first"] = first_sensor_loss_.to_json();
    if (d.at("place") == kDvsSm) d["count"] = dvs_dropped_, d["first"] = first_dvs_drop_.to_json();
  }
}

}  // namespace edflow::retime
