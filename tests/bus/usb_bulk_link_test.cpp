// The bulk IN link ends a packet when the USB FIFO is empty at the time the
// next word could go (or the packet is full), thesis Fig. 5.7. The words
// here are written at known times, up to a quantum ahead of the link; the
// packets it sends (size, arrival) must follow that rule exactly, however
// far the writer runs ahead: a word written just before, at, or just after
// the moment the link looks decides whether the packet goes on.
#include <vector>

#include <gtest/gtest.h>

#include "models/bus/usb_bulk_link.h"
#include "sim/run.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;
using sim::Tick;

namespace {

constexpr Tick kLatency = 10'000;  // the FIFO's write-to-read latency

// Writes word i at times[i] (blocking; the FIFO is deep enough not to stall).
class WordSource : public sim::Pe {
 public:
  SC_HAS_PROCESS(WordSource);
  WordSource(const sc_core::sc_module_name& n, const sim::ClockDomain& clk, std::vector<Tick> times,
             sim::TimedFifo<bus::UsbWord>& out)
      : Pe(n, clk), times_(std::move(times)), out_(out) {
    SC_THREAD(run);
  }

 private:
  void run() {
    for (size_t i = 0; i < times_.size(); ++i) {
      start_item_at(times_[i]);
      emit(out_, bus::UsbWord{static_cast<uint16_t>(i), 0}, 0);
      retire(0);
    }
    finish(out_);
  }
  std::vector<Tick> times_;
  sim::TimedFifo<bus::UsbWord>& out_;
};

struct Recorder : bus::UsbHost {
  json packets = json::array();
  uint16_t next = 0;
  bool in_order = true;
  void on_packet(std::span<const bus::UsbWord> words, Tick arrival) override {
    for (const auto& w : words) in_order = in_order && w.data == next++;
    packets.push_back({words.size(), arrival});
  }
};

uint64_t mix(uint64_t x) {
  x ^= x >> 33; x *= 0xff51afd7ed558ccdULL; x ^= x >> 33;
  return x;
}

// Gaps of 1..120 ns around the link's 50 ns per word, now and then a long one.
std::vector<Tick> write_times(size_t n) {
  std::vector<Tick> t;
  Tick now = 0;
  for (size_t i = 0; i < n; ++i) {
    now += mix(i) % 13 == 0 ? 3'000'000 : (1 + mix(i + 7) % 120) * 1000;
    t.push_back(now);
  }
  return t;
}

// The rule, stated directly: word i is read at max(ready, written + latency),
// takes 2 byte times; the packet ends when it is full or word i+1 was not
// written by then; it arrives after the protocol overhead.
json expected(const std::vector<Tick>& w, const bus::UsbLinkTiming& timing) {
  const Tick ppb = static_cast<Tick>(1e6 / timing.bandwidth_mbyte_s + 0.5);
  const size_t max_words = static_cast<size_t>(timing.max_packet_bytes / 2);
  json packets = json::array();
  Tick ready = 0;
  size_t size = 0;
  for (size_t i = 0; i < w.size(); ++i) {
    ready = std::max(ready, w[i] + kLatency) + 2 * ppb;
    ++size;
    if (size == max_words || i + 1 == w.size() || w[i + 1] > ready) {
      ready += timing.packet_overhead_bytes * ppb;
      packets.push_back({size, ready});
      size = 0;
    }
  }
  return packets;
}

json run_link(const std::vector<Tick>& times, const bus::UsbLinkTiming& timing, Tick quantum) {
  auto r = test::run_isolated([&] {
    sim::ClockDomain clk(100.0), ulpi(60.0);
    sim::TimedFifo<bus::UsbWord> fifo("top.usb_fifo", 1 << 16, kLatency, kLatency);
    Recorder host;
    WordSource src("src", clk, times, fifo);
    bus::UsbBulkLink link("usb", ulpi, timing, fifo, host, nullptr);
    fifo.bind(src.local(), link.local());
    const auto out = sim::run_to_completion(quantum);
    return json{{"deadlock", out.deadlock}, {"packets", host.packets}, {"in_order", host.in_order}};
  }, 120);
  EXPECT_TRUE(r.ok) << r.error;
  return r.value;
}

}  // namespace

TEST(UsbBulkLink, PacketsEndWhereTheFifoIsEmptyOrThePacketIsFull) {
  const auto times = write_times(20000);
  for (int max_bytes : {1024, 64}) {
    bus::UsbLinkTiming timing;
    timing.max_packet_bytes = max_bytes;
    const json want = expected(times, timing);
    ASSERT_GT(want.size(), 100u);
    for (Tick q : {Tick{0}, Tick{1'000'000}, Tick{1'000'000'000'000}}) {
      const json got = run_link(times, timing, q);
      EXPECT_FALSE(got["deadlock"].get<bool>());
      EXPECT_TRUE(got["in_order"].get<bool>());
      ASSERT_EQ(got["packets"].size(), want.size()) << "max " << max_bytes << " quantum " << q;
      EXPECT_EQ(got["packets"], want) << "max " << max_bytes << " quantum " << q;
    }
  }
}
