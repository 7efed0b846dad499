// The work trace's file (retime/work_trace.h) and the FIFO rules the
// re-timer shares with the SystemC channel (sim/fifo_timing.h,
// sim/fifo_occupancy.h), without SystemC.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "retime/retimed_fifo.h"
#include "retime/work_trace.h"

namespace {

using namespace edflow;
using sim::Tick;
namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("edflow_retime_test_" + std::to_string(::getpid()) + "_" + name);
}

// The front end's notes the platform makes before an event reaches the
// packer (version 3): the events before `index` not noted yet were lost,
// at the sensor when sensor_loss says so, else skipped by the DVS state
// machine; every event's handshake is index % 3.
void note_front(retime::WorkTraceWriter& w, uint64_t& next, uint64_t index, Tick born,
                bool (*sensor_loss)(uint64_t) = nullptr) {
  for (; next < index; ++next) {
    if (sensor_loss && sensor_loss(next)) w.note_sensor_loss(next, born - next);
    else w.note_handshake(next, born - next, static_cast<uint8_t>(next % 3), true);
  }
  w.note_handshake(index, born, static_cast<uint8_t>(index % 3), false);
  next = index + 1;
}

TEST(WorkTrace, RoundTripsEveryFieldAndStaysSmall) {
  const fs::path p = temp("roundtrip");
  const Tick q = 10'000;
  std::vector<retime::WorkItem> items;
  {
    retime::WorkTraceWriter w(p.string(), {{"time_quantum_ps", q}, {"what", "test"}}, 2, q, q);
    Tick t = 0, born = 5 * sim::kPsPerUs, r = 0;
    uint64_t index = 3;  // events 0-2 lost before the IP
    uint64_t noted = 0;
    for (int i = 0; i < 1000; ++i) {
      index += i % 97 == 50 ? 1 + i : 1;  // and some later
      t += (i % 7 == 3) ? 1234 : q * static_cast<Tick>(1 + i % 300);  // some not on the quantum
      born += i % 11 == 5 ? 3 * sim::kPsPerUs : 0;
      if (i == 500) born -= 2 * sim::kPsPerUs;  // a timestamp going back: zigzag
      // Item i's slot was freed when item i - 2 was read (+ free): bound
      // when the write time equals that.
      r = t + q;
      const unsigned words = 2 + i % 4, column = i % 2;
      const uint64_t wraps = i == 700 ? 40000 : 0;
      note_front(w, noted, index, born, [](uint64_t n) { return n % 2 == 0; });
      w.add(t, r, born, index, wraps, words, column);
      retime::WorkItem item;  // the fields this test checks; the rest at their defaults
      item.written = t;
      item.born = born;
      item.index = index;
      item.wraps = wraps;
      item.words = static_cast<uint8_t>(words);
      item.column = static_cast<uint8_t>(column);
      items.push_back(item);
    }
    w.note_sensor_loss(index + 1, born + 1);  // after the last record: in the footer
    w.note_handshake(index + 2, born + 2, 2, true);
    w.finish({{"end_time_other_ps", 7}});
    EXPECT_EQ(w.events(), 1000u);
    EXPECT_LT(w.record_bytes(), 8 * (index + 3));  // per input event, lost or not
  }
  const auto t = retime::WorkTrace::load(p.string());
  EXPECT_EQ(t.events(), 1000u);
  EXPECT_EQ(t.key().at("what"), "test");
  EXPECT_EQ(t.footer().at("end_time_other_ps"), 7);
  size_t i = 0;
  uint64_t next = 0;
  t.for_each([&](const retime::WorkItem& it) {
    ASSERT_LT(i, items.size());
    EXPECT_EQ(it.handshake, it.index % 3) << i;
    ASSERT_EQ(it.lost_n, it.index - next) << i;
    for (uint32_t k = 0; k < it.lost_n; ++k) {
      const retime::LostEvent& l = it.lost[k];
      EXPECT_EQ(l.index, next + k) << i;
      EXPECT_EQ(l.born, it.born - l.index) << i;
      EXPECT_EQ(l.at_sensor, l.index % 2 == 0) << i;
      EXPECT_EQ(l.handshake, l.at_sensor ? 0u : l.index % 3) << i;
    }
    next = it.index + 1;
    EXPECT_EQ(it.written, items[i].written) << i;
    EXPECT_EQ(it.born, items[i].born) << i;
    EXPECT_EQ(it.wraps, items[i].wraps) << i;
    EXPECT_EQ(it.index, items[i].index) << i;
    EXPECT_EQ(it.words, items[i].words) << i;
    EXPECT_EQ(it.column, items[i].column) << i;
    ++i;
  });
  EXPECT_EQ(i, items.size());
  ASSERT_EQ(t.lost_after().size(), 2u);
  EXPECT_EQ(t.lost_after()[0].index, next);
  EXPECT_TRUE(t.lost_after()[0].at_sensor);
  EXPECT_EQ(t.lost_after()[1].index, next + 1);
  EXPECT_FALSE(t.lost_after()[1].at_sensor);
  EXPECT_EQ(t.lost_after()[1].handshake, 2u);
  fs::remove(p);
}

// Events reaching the packer without the DVS state machine's note, or with
// a gap nobody lost, are the recorder's bug: refused, not written.
TEST(WorkTrace, RefusesEventsTheFrontEndDidNotNote) {
  const fs::path p = temp("unnoted");
  retime::WorkTraceWriter w(p.string(), {{"time_quantum_ps", 1}}, 4, 1, 1);
  EXPECT_THROW(w.add(1, 2, 0, 0, 0, 3, 1), std::logic_error);
  retime::WorkTraceWriter v((p.string() + "2"), {{"time_quantum_ps", 1}}, 4, 1, 1);
  v.note_handshake(1, 0, 0, false);
  EXPECT_THROW(v.add(1, 2, 0, 1, 0, 3, 1), std::logic_error);  // event 0 lost by nobody
}

// The IP's part of a record (version 2): every IpWork field, the ring size
// and the clears kept as "the last one" where they repeat.
TEST(WorkTrace, RoundTripsTheIpsWork) {
  const fs::path p = temp("ip");
  const Tick q = 10'000;
  std::vector<retime::IpWork> ips;
  {
    retime::WorkTraceWriter w(p.string(), {{"time_quantum_ps", q}}, 4, q, q);
    Tick ip_t = 0;
    uint64_t noted = 0;
    for (int i = 0; i < 500; ++i) {
      retime::IpWork ip;
      ip_t += i % 13 == 7 ? 777 : q * static_cast<Tick>(1 + i % 40);  // some off the quantum
      ip.written = ip_t;
      ip.pre_rotated = i % 50 == 3;
      ip.rotated = i % 50 == 4;
      ip.corner_checked = i % 3 == 0;
      ip.corner = i % 3 == 0 || i % 7 == 0;
      ip.matched = i % 5 == 0;
      ip.skipped = i % 17 == 0;
      ip.ring = i % 9 == 0 ? 0 : i < 300 ? 12 : 16;  // border events, then another ring
      ip.clears = i % 100 == 99 ? std::array<uint16_t, 3>{512, 0, 3} : std::array<uint16_t, 3>{2, 2, 2};
      ips.push_back(ip);
      note_front(w, noted, static_cast<uint64_t>(i), 0);
      w.add(ip_t + 5 * q, ip_t + 6 * q, 0, static_cast<uint64_t>(i), 0, 2, 0, ip);
    }
    w.finish({});
    EXPECT_LT(w.record_bytes(), 8 * 500u);
  }
  size_t i = 0;
  retime::WorkTrace::load(p.string()).for_each([&](const retime::WorkItem& it) {
    ASSERT_LT(i, ips.size());
    const retime::IpWork& a = it.ip;
    const retime::IpWork& b = ips[i];
    EXPECT_EQ(a.written, b.written) << i;
    EXPECT_EQ(a.pre_rotated, b.pre_rotated) << i;
    EXPECT_EQ(a.rotated, b.rotated) << i;
    EXPECT_EQ(a.corner_checked, b.corner_checked) << i;
    EXPECT_EQ(a.corner, b.corner) << i;
    EXPECT_EQ(a.matched, b.matched) << i;
    EXPECT_EQ(a.skipped, b.skipped) << i;
    EXPECT_EQ(a.ring, b.ring) << i;
    EXPECT_EQ(a.clears, b.clears) << i;
    ++i;
  });
  EXPECT_EQ(i, ips.size());
  fs::remove(p);
}

// What loading a trace that starts with `head` throws ("" if it loads).
std::string load_error(const std::string& name, const std::string& head) {
  const fs::path p = temp(name);
  { std::ofstream(p) << head; }
  std::string what;
  try {
    retime::WorkTrace::load(p.string());
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  fs::remove(p);
  return what;
}

// A trace of an earlier version is refused by its version, telling how to
// record it again where `names_record_work`.
void expect_refused_by_version(int version, bool names_record_work) {
  const std::string v = std::to_string(version);
  const std::string e = load_error("v" + v, "edflow-vp work trace " + v + "\n{}\n");
  ASSERT_FALSE(e.empty()) << "a version " << v << " trace loaded";
  EXPECT_NE(e.find("version " + v), std::string::npos) << e;
  if (names_record_work) {
    EXPECT_NE(e.find("--record-work"), std::string::npos) << e;
  }
}

// Version 3 codes its records the old way.
TEST(WorkTrace, RefusesAVersion3TraceByName) { expect_refused_by_version(3, true); }
// Version 2 has no front-end part.
TEST(WorkTrace, RefusesAVersion2TraceByName) { expect_refused_by_version(2, false); }
// Version 1 has no IP part.
TEST(WorkTrace, RefusesAVersion1TraceByName) { expect_refused_by_version(1, true); }

TEST(WorkTrace, FlagsAWriteAtItsSlotsFreeTime) {
  const fs::path p = temp("bound");
  {
    // Depth 1, free latency 5: item 1 written when item 0's read + 5 is bound.
    retime::WorkTraceWriter w(p.string(), {{"time_quantum_ps", 1}}, 1, 5, 1);
    for (uint64_t i = 0; i < 3; ++i) w.note_handshake(i, 0, 0, false);
    w.add(10, 20, 0, 0, 0, 2, 0);
    w.add(25, 30, 0, 1, 0, 2, 0);  // 20 + 5: bound
    w.add(40, 50, 0, 2, 0, 2, 0);  // 30 + 5 = 35 < 40: not
    w.finish({});
  }
  std::vector<bool> bound;
  retime::WorkTrace::load(p.string()).for_each([&](const retime::WorkItem& it) { bound.push_back(it.slot_bound); });
  EXPECT_EQ(bound, (std::vector<bool>{false, true, false}));
  fs::remove(p);
}

TEST(WorkTrace, RefusesWhatIsNotACompleteTrace) {
  const fs::path p = temp("bad");
  { std::ofstream(p) << "hello\n"; }
  EXPECT_THROW(retime::WorkTrace::load(p.string()), std::runtime_error);
  {
    retime::WorkTraceWriter w(p.string(), {{"time_quantum_ps", 1}}, 4, 1, 1);
    uint64_t noted = 0;
    for (Tick t = 1; t < 100; ++t) {
      note_front(w, noted, t, 0);
      w.add(t * 3, t * 3 + 1, 0, t, 0, 3, 1);
    }
    w.finish({});
  }
  EXPECT_NO_THROW(retime::WorkTrace::load(p.string()));
  fs::resize_file(p, fs::file_size(p) - 20);  // cut short
  try {
    retime::WorkTrace::load(p.string());
    ADD_FAILURE() << "a cut trace loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(retime::WorkTrace::load((p.string() + ".none")), std::runtime_error);
  fs::remove(p);
}

// A trace of several blocks with every kind of record (lost events, raw
// times, new shapes, wraps), then each byte of its blocks changed in turn
// (a sample of them) and the file cut at many lengths: every one is
// refused naming the file, a changed byte naming its block; none crashes.
TEST(WorkTrace, RefusesACorruptOrCutTraceNamingThePlace) {
  const fs::path p = temp("corrupt");
  const Tick q = 10'000;
  {
    retime::WorkTraceWriter w(p.string(), {{"time_quantum_ps", q}}, 3, q, q);
    Tick t = 0, ip_t = 0, born = 0;
    uint64_t index = 0, noted = 0;
    for (int i = 0; i < 60000; ++i) {
      index += i % 101 == 7 ? 3 : 1;
      born += sim::kPsPerUs * static_cast<Tick>(i % 13) + (i % 997 == 5 ? 17 : 0);
      ip_t = std::max(ip_t + q, born + q * static_cast<Tick>(23 + 20 * (i % 3)));
      t = std::max(t + q, ip_t + q * static_cast<Tick>(i % 5 == 0 ? 313 : 78));
      retime::IpWork ip;
      ip.written = ip_t;
      ip.matched = i % 5 == 0;
      ip.corner = ip.corner_checked = i % 5 == 0;
      ip.ring = i % 50 == 0 ? 0 : 12;
      ip.clears = ip.matched ? std::array<uint16_t, 3>{62, 38, 26} : std::array<uint16_t, 3>{2, 2, 2};
      note_front(w, noted, index, born, [](uint64_t n) { return n % 3 == 0; });
      w.add(t, t + q, born, index, i % 4000 == 9 ? 70000 : 0, 3 + i % 2, 1 + i % 2, ip);
    }
    w.finish({});
    EXPECT_LT(w.record_bytes(), 6 * 60000u);
  }
  const auto good = retime::WorkTrace::load(p.string());
  ASSERT_EQ(good.events(), 60000u);
  const std::string bytes = [&] {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }();
  const size_t from = bytes.find('\n', bytes.find('\n') + 1) + 1;
  const size_t to = from + good.record_bytes();
  ASSERT_GT(good.record_bytes(), 2u * 65536) << "fewer than three blocks";
  const auto refused = [&](const std::string& file, const char* place) {
    { std::ofstream(p, std::ios::binary | std::ios::trunc) << file; }
    try {
      retime::WorkTrace::load(p.string());
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      return what.find(p.string()) != std::string::npos && (!place || what.find(place) != std::string::npos);
    }
    return false;
  };
  for (size_t at = from; at < to; at += 997) {
    std::string bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ (1 << (at % 8)));
    EXPECT_TRUE(refused(bad, "block ")) << "byte " << at << " changed";
  }
  for (size_t n = 0; n < bytes.size(); n += 1009) EXPECT_TRUE(refused(bytes.substr(0, n), nullptr)) << "cut at " << n;
  fs::remove(p);
}

TEST(WorkTrace, AnUnfinishedTraceLeavesNoFile) {
  const fs::path p = temp("unfinished");
  {
    retime::WorkTraceWriter w(p.string(), {{"time_quantum_ps", 1}}, 4, 1, 1);
    w.note_handshake(0, 0, 0, false);
    w.add(1, 2, 0, 0, 0, 3, 1);
  }  // an interrupted run: no finish()
  EXPECT_FALSE(fs::exists(p));
}

// w_n = max(t, r_{n-D} + free, w_{n-1}), r_n = max(t, w_n + lat, r_{n-1}).
TEST(FifoRules, WriteAndReadTimesFollowTheRules) {
  sim::FifoTiming<sim::TimesOnly> q(2, 10, 3, 4);
  q.write(q.write_time(0));     // item 0 at 0
  q.write(q.write_time(5));     // item 1 at 5
  EXPECT_TRUE(q.full());
  EXPECT_EQ(q.read_time(0), 10u);  // 0 + latency
  q.read(q.read_time(0));          // item 0 read at 10
  EXPECT_EQ(q.write_time(6), 13u);  // slot of item 0 free at 10 + 3
  EXPECT_EQ(q.write_time(20), 20u);
  q.write(13);
  EXPECT_EQ(q.read_time(11), 15u);  // item 1: 5 + 10
  q.read(15);
  // At most 1 item in the FIFO from 14 on? Item 1 is in it until its read
  // at 15, item 2 after: from 15.
  EXPECT_EQ(q.level_at_most_from(1, 14), 15u);
  EXPECT_EQ(q.level_at_most_from(1, 16), 16u);
  EXPECT_EQ(q.level_at(14), 2u);  // item 1 (read at 15) and item 2
  EXPECT_EQ(q.level_at(15), 1u);
}

TEST(RetimedFifo, OccupancyIsTimeWeighted) {
  struct Slot {
    Tick written = 0, read = 0;
  };
  retime::RetimedFifo<Slot> f(4, 1, 1);
  f.write(0);    // level 1 from 0
  f.write(10);   // 2 from 10
  f.read(20);    // item 0 read at 20: 1
  f.read(30);    // item 1 at 30: 0
  const auto j = f.report(40, 0, "w", "r");
  EXPECT_EQ(j["occupancy"]["max"], 2);
  EXPECT_DOUBLE_EQ(j["occupancy"]["mean"].get<double>(), (10 * 1 + 10 * 2 + 10 * 1) / 40.0);
  EXPECT_EQ(j["pushes"], 2);
  EXPECT_EQ(j["reader_starved_time"], 20 - 20 + 30 - 30);
}

}  // namespace
