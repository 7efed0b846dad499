#include "platforms/davis346zynq/host/host_sink.h"

namespace edflow::davis {

HostSink::HostSink(const std::string& path, std::unique_ptr<io::EventWriter> writer)
    : stats_(path),
      events_(stats_.counter("events", "events", "events received by the host")),
      results_(stats_.counter("results", "words", "EDFLOW result words received")),
      packets_(stats_.counter("packets", "packets", "bulk packets received")),
      latency_(stats_.distribution("latency", "us", "sensor to host latency per event",
                                   static_cast<double>(sim::kPsPerUs))),
      writer_(std::move(writer)) {
  stats_.declare_power(sim::unpriced_power("the host PC is off chip"));
  pending_.reserve(4096);
}

// Without close() (the run failed) the writer goes unfinished: no file.
HostSink::~HostSink() = default;

void HostSink::on_packet(std::span<const bus::UsbWord> words, sim::Tick arrival) {
  ++packets_;
  // Counted once per packet (the group has no time, so its counters have no
  // windows): per word, each counter's windows test and store.
  uint64_t events = 0, results = 0;
  for (const auto& w : words) {
    const auto d = decoder_.feed(w.data);
    results += d.is_result;
    if (flow_) {
      if (d.is_result) flow_word_ = d.result;
      if (d.is_event) {
        flow_row();
        flow_event_ = d.ev;
        flow_pending_ = true;
      }
    }
    if (!d.is_event) continue;
    ++events;
    if (w.born && arrival >= w.born) latency_.sample(arrival - w.born);
    if (writer_) {
      pending_.push_back(d.ev);
      if (pending_.size() == pending_.capacity()) flush();
    }
  }
  events_ += events;
  results_ += results;
}

void HostSink::flush() {
  if (writer_ && !pending_.empty()) writer_->write(pending_);
  pending_.clear();
}

void HostSink::record_flow(std::FILE* f) {
  flow_ = f;
  if (f) std::fputs("t_us,x,y,p,abmof_word\n", f);
}

void HostSink::flow_row() {
  if (!flow_pending_) return;
  if (flow_word_ >= 0)
    std::fprintf(flow_, "%lld,%u,%u,%u,%d\n", static_cast<long long>(flow_event_.t_us), flow_event_.x,
                 flow_event_.y, flow_event_.p, flow_word_);
  else
    std::fprintf(flow_, "%lld,%u,%u,%u,\n", static_cast<long long>(flow_event_.t_us), flow_event_.x,
                 flow_event_.y, flow_event_.p);
  flow_pending_ = false;
  flow_word_ = -1;
}

void HostSink::close() {
  if (flow_) flow_row();
  flow_ = nullptr;
  flush();
  if (writer_) writer_->close();
  writer_.reset();
}

}  // namespace edflow::davis
