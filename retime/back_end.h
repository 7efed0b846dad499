// The back end as the re-timers drive it (back_end_retimer.h): the IP's
// output FIFO, the output packer, the USB FIFO, the USB bulk link and the
// host, each item timed by the shared rules (sim/fifo_timing.h,
// sim/pe_rules.h, the packer's and link's formulas). Fed either the IP's
// recorded write times (retime_back_end) or the times the re-timed chain
// gives (chain_retimer.h).
#pragma once
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/bus/usb_link_timing.h"
#include "models/bus/usb_types.h"
#include "platforms/davis346zynq/pl/output_packer_timing.h"
#include "retime/back_end_retimer.h"
#include "retime/retimed_fifo.h"
#include "retime/retimed_pe.h"

namespace edflow::retime {

using sim::Tick;

struct OutSlot {
  Tick written = 0, read = 0;
  Tick born = 0;
  uint64_t wraps = 0;
  uint8_t words = 0, column = 0;
};

enum class WordKind : uint8_t { other, event, result };
struct UsbSlot {
  Tick written = 0, read = 0;
  Tick stamp = 0;  // the column word's sensor time (UsbWord::born)
  WordKind kind = WordKind::other;
};

// The back end as the platform builds it (davis346zynq.cpp): the IP's
// output FIFO, the packer, the USB FIFO (both in the PL clock's latency),
// the link on the ULPI clock, the host.
class BackEnd {
 public:
  BackEnd(const WorkTrace& t, const BackEndParams& p)
      : p_(p),
        pl_(p.pl_period()),
        with_result_(t.key().at("with_result").get<bool>()),
        out_(static_cast<size_t>(p.output_fifo_depth), pl_, pl_),
        usb_(static_cast<size_t>(p.usb_fifo_depth), pl_, pl_),
        packer_(static_cast<double>(pl_)),
        link_(static_cast<double>(t.key().at("usb_period_ps").get<Tick>())),
        flow_latency_(static_cast<double>(pl_)),
        timing_{p.usb_max_packet_bytes, p.usb_bandwidth_mbyte_s, p.usb_packet_overhead_bytes},
        ps_per_byte_(bus::usb_ps_per_byte(timing_)),
        word_time_(bus::usb_word_time(ps_per_byte_)),
        max_words_(bus::usb_packet_words(timing_)),
        throttle_(static_cast<size_t>(p.usb_throttle_level)) {}

  // False at the first event whose IP write time would change.
  bool event(uint64_t i, const WorkItem& it) {
    if (!feed(i, it)) return false;
    consume();
    return true;
  }
  // The re-timed chain's last PE (DensityCheckAndFeedback) writes the event,
  // wanted at `want`: its write time (the FIFO may hold it back).
  Tick event_from_chain(const WorkItem& it, Tick want) {
    const Tick w = out_.write_blocking(want);
    fill(out_.q.slot(out_.q.pushed() - 1), it);
    consume();
    return w;
  }

 private:
  // The packer takes the event in the IP's output FIFO and sends its words.
  void consume() {
    pause();
    const Tick r = out_.read(packer_.ready());
    packer_.begin(r);
    const OutSlot& s = out_.q.slot(out_.q.popped() - 1);
    flow_latency_.sample(r - s.born);
    const uint64_t n = s.wraps + s.words;
    for (uint64_t k = 0; k < n; ++k) put_word(s, k);
    words_ += n;
    packer_.retire(pl_ * davis::packer_ii_cycles(n));
    // The link as far as the words so far take it: any order gives the same
    // times, and close behind the packer its slots are still in the cache
    // (lagging by the throttle's 10001 words, each read was a miss).
    advance_link([] { return true; });
  }

 public:
  // The IP's output is over: the packer's last pause, its close, the link drains.
  void finish() {
    pause();
    usb_closed_ = true;
    advance_link([] { return true; });
  }

  // Report-shaped figures (back_end_retimer.h Retimed::report). chain: the
  // IP's output FIFO's writer was re-timed too, and nothing before `end` of
  // the recorded run but `end_other` is kept.
  nlohmann::json report(const WorkTrace& t, bool chain, Tick end_other);
  const std::optional<Change>& changed() const { return changed_; }
  Tick last_time() const {
    return std::max({out_.q.last_push(), out_.q.last_pop(), usb_.q.last_push(), usb_.q.last_pop()});
  }

 private:
  // Event i enters the IP output FIFO when it did in the recorded run, or
  // the function may change (see back_end_retimer.h).
  bool feed(uint64_t i, const WorkItem& it) {
    const size_t d = out_.q.depth();
    const Tick w = out_.q.write_time(it.written);
    if (it.slot_bound ? !(i >= d && out_.q.slot(i - d).read + out_.q.free_latency() == it.written)
                      : w != it.written) {
      changed_ = Change{it.index, i, kOutputFifo,
                        it.slot_bound ? "the IP waited for room here in the recorded run and would not now wait "
                                        "as long: its timing changes"
                                      : "full: the IP would wait for room, which it did not in the recorded run"};
      return false;
    }
    fill(out_.write(w), it);
    return true;
  }
  static void fill(OutSlot& s, const WorkItem& it) {
    s.born = it.born;
    s.wraps = it.wraps;
    s.words = it.words;
    s.column = it.column;
  }

  // The programmable full flag (TimedFifo::when_level_at_most): the packer
  // waits until at most throttle words are in the USB FIFO.
  void pause() {
    const Tick start = packer_.ready();
    const Tick from = std::max(start, usb_.q.last_push());
    Tick t = from;
    if (throttle_ < usb_.q.depth()) {
      advance_link([this] { return usb_.q.unread() > throttle_; });
      t = usb_.q.level_at_most_from(throttle_, from);
    }
    throttled_ += t - start;
    packer_.advance_to(t);
  }

  // Word k of the event in slot s (OutputPacker::run's send).
  void put_word(const OutSlot& s, uint64_t k) {
    const Tick want = packer_.want(pl_ * davis::packer_word_cycles(k));
    advance_link([this] { return usb_.q.full(); });
    const Tick w = usb_.write_blocking(want);
    UsbSlot& u = usb_.q.slot(usb_.q.pushed() - 1);
    const bool column = k >= s.wraps && k - s.wraps == s.column;
    const bool result = with_result_ && k >= s.wraps && k - s.wraps == s.words - 1u;
    u.stamp = column ? s.born : 0;
    u.kind = column ? WordKind::event : result ? WordKind::result : WordKind::other;
    packer_.emitted(want, w);
  }

  // The link (UsbBulkLink::run) goes on while more() or while a packet end
  // can be decided; it stops where the next word's write time decides.
  template <class More>
  void advance_link(More more) {
    for (;;) {
      if (check_pending_) {
        if (!bus::usb_packet_full(n_, max_words_)) {
          if (usb_.q.unread()) {
            if (usb_.q.slot(usb_.q.popped()).written <= link_.ready()) {
              check_pending_ = false;
              continue;
            }
          } else if (!usb_closed_) {
            return;
          }
        }
        end_packet();
        check_pending_ = false;
        continue;
      }
      if (link_done_ || !more()) return;
      if (!usb_.q.unread()) {
        if (usb_closed_) {
          if (n_) end_packet();
          link_done_ = true;
        }
        return;
      }
      const Tick r = usb_.read(link_.ready());
      link_.begin(r);
      link_.retire(word_time_);
      packet_reads_.push_back(r);
      const UsbSlot& u = usb_.q.slot(usb_.q.popped() - 1);
      if (u.kind == WordKind::event) packet_events_.push_back(u.stamp);
      packet_results_ += u.kind == WordKind::result;
      ++n_;
      check_pending_ = true;
    }
  }

  // UsbBulkLink::end_packet and HostSink::on_packet.
  void end_packet() {
    const size_t bytes = n_ * 2;
    ++packets_;
    bytes_ += bytes;
    packet_bytes_.sample(bytes);
    const Tick arrival = bus::usb_packet_arrival(timing_, ps_per_byte_, link_.ready());
    if (bytes > static_cast<size_t>(bus::kUsb2HighSpeedBulkMaxPacket)) ++oversize_;
    ++host_packets_;
    host_results_ += packet_results_;
    host_events_ += packet_events_.size();
    for (const Tick stamp : packet_events_)
      if (stamp && arrival >= stamp) host_latency_.sample(arrival - stamp);
    for (const Tick r : packet_reads_) link_.output_at(arrival, r);  // the link's outputs
    link_.advance_to(arrival);
    packet_events_.clear();
    packet_reads_.clear();
    packet_results_ = 0;
    n_ = 0;
  }

  BackEndParams p_;
  Tick pl_;
  bool with_result_;
  RetimedFifo<OutSlot> out_;
  RetimedFifo<UsbSlot> usb_;
  RetimedPe packer_, link_;
  sim::Distribution flow_latency_;
  bus::UsbLinkTiming timing_;
  Tick ps_per_byte_, word_time_;
  size_t max_words_, throttle_;
  uint64_t words_ = 0;
  Tick throttled_ = 0;
  // The link's packet in progress.
  size_t n_ = 0;
  bool check_pending_ = false, usb_closed_ = false, link_done_ = false;
  std::vector<Tick> packet_events_;  // the packet's event words' sensor times
  std::vector<Tick> packet_reads_;   // when the link read each of the packet's words
  uint64_t packet_results_ = 0;
  uint64_t packets_ = 0, bytes_ = 0, oversize_ = 0;
  sim::Distribution packet_bytes_{1.0};
  uint64_t host_packets_ = 0, host_events_ = 0, host_results_ = 0;
  sim::Distribution host_latency_{static_cast<double>(sim::kPsPerUs)};
  std::optional<Change> changed_;
};


}  // namespace edflow::retime
