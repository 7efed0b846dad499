#include "sim/trace_timeline.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sim/pe.h"

namespace edflow::sim {

namespace {

constexpr int kPePid = 1, kCounterPid = 2;

// Microseconds with three decimals: the tick's exact nanoseconds.
std::string us(Tick t) {
  const Tick ns = t / 1000;
  return fmt::format("{}.{:03}", ns / 1000, ns % 1000);
}

std::string json_str(std::string_view s) { return nlohmann::json(std::string(s)).dump(); }

// Instants whose number is a register value, not an event index.
bool value_instant(std::string_view what) { return what == "register_write" || what == "register_issued"; }

}  // namespace

bool name_matches(const std::string& p, const std::string& n) {
  size_t i = 0, j = 0, star = std::string::npos, mark = 0;
  while (j < n.size()) {
    if (i < p.size() && (p[i] == '?' || p[i] == n[j])) {
      ++i, ++j;
    } else if (i < p.size() && p[i] == '*') {
      star = i++;
      mark = j;
    } else if (star != std::string::npos) {
      i = star + 1;
      j = ++mark;
    } else {
      return false;
    }
  }
  while (i < p.size() && p[i] == '*') ++i;
  return i == p.size();
}

TimelineTrace::TimelineTrace(const TraceOptions& o) : o_(o), tmp_(o.timeline + ".tmp") {
  f_ = std::fopen(tmp_.c_str(), "w");
  if (!f_) throw std::runtime_error("--timeline: cannot write " + tmp_);
  std::fputs("{\"displayTimeUnit\":\"ns\",\"traceEvents\":[\n", f_);
  put(fmt::format(R"({{"name":"process_name","ph":"M","pid":{},"tid":0,"args":{{"name":"PEs"}}}})", kPePid));
  put(fmt::format(R"({{"name":"process_name","ph":"M","pid":{},"tid":0,"args":{{"name":"FIFO levels and registers"}}}})",
                  kCounterPid));
}

TimelineTrace::~TimelineTrace() {
  try {
    finish(kNever);  // an error or an interrupt before the run's end: keep what was traced
  } catch (...) {
  }
}

void TimelineTrace::put(const std::string& event) {
  if (!first_) std::fputs(",\n", f_);
  first_ = false;
  if (std::fputs(event.c_str(), f_) < 0) write_error_ = true;
}

bool TimelineTrace::take(Tick t) {
  if (done_ || !o_.in_window(t)) return false;
  if (records_ >= o_.max_records) {
    truncated_ = true;
    return false;
  }
  ++records_;
  return true;
}

int TimelineTrace::track(std::string_view name, int pid) {
  auto it = tracks_.find(name);
  if (it != tracks_.end()) return it->second;
  const int tid = static_cast<int>(tracks_.size()) + 1;
  tracks_.emplace(std::string(name), tid);
  put(fmt::format(R"({{"name":"thread_name","ph":"M","pid":{},"tid":{},"args":{{"name":{}}}}})", pid, tid,
                  json_str(name)));
  return tid;
}

void TimelineTrace::item(const Pe& pe, Tick start, Tick busy_end, Tick stall, const char* kind,
                         uint64_t index) {
  if (!take(start)) return;
  put(fmt::format(
      R"({{"name":"{}","cat":"item","ph":"X","ts":{},"dur":{},"pid":{},"tid":{},"args":{{"event":{},"stall_ns":{}}}}})",
      kind, us(start), us(busy_end + stall - start), kPePid, track(pe.name(), kPePid), index, stall / 1000));
}

void TimelineTrace::level(const FifoBase& f, Tick t, size_t level) {
  if (!take(t)) return;
  put(fmt::format(R"({{"name":{},"cat":"fifo","ph":"C","ts":{},"pid":{},"args":{{"level":{}}}}})",
                  json_str(f.path()), us(t), kCounterPid, level));
}

void TimelineTrace::instant(std::string_view place, const char* what, Tick t, uint64_t index) {
  if (!take(t)) return;
  put(fmt::format(R"({{"name":"{}","cat":"instant","ph":"i","s":"t","ts":{},"pid":{},"tid":{},"args":{{"{}":{}}}}})",
                  what, us(t), kPePid, track(place, kPePid),
                  value_instant(what) ? "value" : "event", index));
}

// Both ends inside the window, or neither is drawn (a dangling arrow).
void TimelineTrace::flow(std::string_view from, Tick t_from, std::string_view to, Tick t_to,
                         const char* what, uint64_t id) {
  if (done_ || !o_.in_window(t_from) || !o_.in_window(t_to)) return;
  if (records_ + 2 > o_.max_records) {
    truncated_ = true;
    return;
  }
  records_ += 2;
  put(fmt::format(R"({{"name":{},"cat":"register_flow","ph":"s","id":{},"ts":{},"pid":{},"tid":{}}})",
                  json_str(what), id, us(t_from), kPePid, track(from, kPePid)));
  put(fmt::format(R"({{"name":{},"cat":"register_flow","ph":"f","bp":"e","id":{},"ts":{},"pid":{},"tid":{}}})",
                  json_str(what), id, us(t_to), kPePid, track(to, kPePid)));
}

void TimelineTrace::value(std::string_view name, Tick t, uint64_t v) {
  if (!take(t)) return;
  put(fmt::format(R"({{"name":{},"cat":"register","ph":"C","ts":{},"pid":{},"args":{{"value":{}}}}})",
                  json_str(name), us(t), kCounterPid, v));
}

void TimelineTrace::finish(Tick end) {
  if (done_) return;
  done_ = true;
  const std::string to = o_.to == kNever ? "null" : us(o_.to);
  std::fputs(fmt::format("\n],\"otherData\":{{\"tool\":\"edflow-vp\",\"window_us\":[{},{}],\"end_us\":{},"
                         "\"records\":{},\"max_records\":{},\"truncated\":{}}}}}\n",
                         us(o_.from), to, end == kNever ? "null" : us(end), records_, o_.max_records,
                         truncated_ ? "true" : "false")
                 .c_str(),
             f_);
  const bool ok = std::fclose(f_) == 0 && !write_error_;
  f_ = nullptr;
  if (!ok) throw std::runtime_error("--timeline: error while writing " + tmp_);
  std::filesystem::rename(tmp_, o_.timeline);
}

}  // namespace edflow::sim
