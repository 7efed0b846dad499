// Streams that end early or hold nothing readable: a file cut mid-batch
// hands out every event before the cut and then names the cut; EVT 2.0/3.0
// without a time base is an error, not an empty stream; short_input() names
// a stream with no event or fewer than its file declares.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstring>

#include "io/replay_filter.h"
#include "tests/io/io_test_util.h"

namespace edflow::io {
namespace {

// The events a reader hands out before it throws, and the error's text.
struct UntilError {
  std::vector<Event> events;
  std::string error = "no error";
};

UntilError read_until_error(EventReader& r, size_t batch) {
  UntilError out;
  std::vector<Event> buf(batch);
  try {
    while (size_t n = r.read(buf)) out.events.insert(out.events.end(), buf.begin(), buf.begin() + long(n));
  } catch (const FormatError& e) {
    out.error = e.what();
  }
  return out;
}

std::vector<Event> ramp(size_t n) {
  std::vector<Event> v;
  for (size_t i = 0; i < n; ++i)
    v.push_back({int64_t(1000 + i * 7), uint16_t(i % 346), uint16_t(i % 260), uint8_t(i % 2)});
  return v;
}

// Every writer's format, cut a few bytes short: one big batch must still
// hand out the events before the cut (the issue: inspect printed "events:
// 0" for an AEDAT 2.0 file cut after 3,350 events), then the error.
TEST(ShortReads, ACutMidBatchKeepsTheEventsBeforeIt) {
  test::TempDir dir;
  const auto events = ramp(20000);
  StreamInfo info;
  info.width = 346;
  info.height = 260;
  for (Format f : {Format::Aedat2, Format::Aedat4, Format::Evt2, Format::Evt3, Format::Dat, Format::Csv,
                   Format::RpgText}) {
    SCOPED_TRACE(to_string(f));
    const std::string whole = dir.file("whole." + to_string(f));
    auto w = open_writer(whole, info, f);
    for (size_t i = 0; i < events.size(); i += 1000)  // AEDAT 4.0: one packet per write
      w->write(std::span<const Event>(events).subspan(i, 1000));
    w->close();
    const std::string bytes = test::read_bytes(whole);
    // Cut inside the last record (text: inside a line's number), keeping the header.
    const size_t cut = f == Format::Aedat4 ? bytes.size() - 5 : bytes.size() - 3;
    const std::string path = dir.file("cut." + to_string(f));
    test::write_bytes(path, bytes.substr(0, cut));
    ReaderOptions o;
    o.format = f;
    auto r = open_reader(path, o);
    UntilError got = read_until_error(*r, 1 << 16);
    ASSERT_GT(got.events.size(), 0u) << got.error;
    ASSERT_LE(got.events.size(), events.size());
    // What was handed out is the file's prefix, and its count is kept.
    for (size_t i = 0; i < got.events.size(); ++i) ASSERT_EQ(got.events[i], events[i]) << i;
    EXPECT_EQ(r->counts().events, got.events.size());
    if (f == Format::Csv || f == Format::RpgText) continue;  // a cut number can still parse
    EXPECT_NE(got.error.find("truncated"), std::string::npos) << got.error;
    // The error stays: a second read does not pretend the stream ended.
    std::vector<Event> more(16);
    EXPECT_THROW(r->read(more), FormatError);
  }
}

TEST(ShortReads, AedatTwoCutAfter3350Events) {
  test::TempDir dir;
  StreamInfo info;
  info.width = 346;
  info.height = 260;
  auto w = open_writer(dir.file("a.aedat"), info, Format::Aedat2);
  w->write(ramp(6676));
  w->close();
  const std::string bytes = test::read_bytes(dir.file("a.aedat"));
  const size_t header = bytes.size() - 6676 * 8;
  test::write_bytes(dir.file("cut.aedat"), bytes.substr(0, header + 3350 * 8 + 5));
  ReaderOptions skip;
  skip.policy = BadDataPolicy::SkipAndCount;  // as inspect reads
  auto r = open_reader(dir.file("cut.aedat"), skip);
  UntilError got = read_until_error(*r, 1 << 16);
  EXPECT_EQ(got.events.size(), 3350u);
  EXPECT_NE(got.error.find(
                fmt::format("offset {}: truncated: the last record has 5 of its 8 bytes", header + 3350 * 8)),
            std::string::npos)
      << got.error;
}

// The replay filter (run, convert) passes the events before a cut on too.
TEST(ShortReads, ReplayFilterKeepsTheEventsBeforeACut) {
  test::TempDir dir;
  StreamInfo info;
  info.width = 346;
  info.height = 260;
  auto w = open_writer(dir.file("a.aedat"), info, Format::Aedat2);
  w->write(ramp(5000));
  w->close();
  const std::string bytes = test::read_bytes(dir.file("a.aedat"));
  test::write_bytes(dir.file("cut.aedat"), bytes.substr(0, bytes.size() - 3));
  ReplayOptions window;
  window.from_us = 7;  // not the plain path's first batch only
  ReplayFilter f(open_reader(dir.file("cut.aedat")), window);
  UntilError got = read_until_error(f, 1 << 16);
  EXPECT_EQ(got.events.size(), 4998u);  // 5000, less the one before the window and the cut one
  EXPECT_NE(got.error.find("truncated"), std::string::npos) << got.error;
}

template <typename T>
std::string words(std::initializer_list<T> w) {
  std::string out(w.size() * sizeof(T), '\0');
  std::memcpy(out.data(), std::data(w), out.size());
  return out;
}

// CD words but no EVT_TIME_HIGH: was "0 events" and exit 0.
TEST(ShortReads, EvtWithoutTimeHighIsAnError) {
  test::TempDir dir;
  const std::string evt2 = "% evt 2.0\n% format EVT2;height=720;width=1280\n% end\n" +
                           words<uint32_t>({0x10000803u, 0x00400C04u, 0x10801005u});
  test::write_bytes(dir.file("a.raw"), evt2);
  std::string err = test::error_of(dir.file("a.raw"));
  EXPECT_NE(err.find("no EVT_TIME_HIGH word in the stream: its 3 CD events have no time base"),
            std::string::npos)
      << err;
  const std::string evt3 =
      "% evt 3.0\n% format EVT3;height=720;width=1280\n% end\n" + words<uint16_t>({0x000A, 0x2803, 0x2804});
  test::write_bytes(dir.file("b.raw"), evt3);
  err = test::error_of(dir.file("b.raw"));
  EXPECT_NE(err.find("no EVT_TIME_HIGH word in the stream: its 2 CD events have no time base"),
            std::string::npos)
      << err;
  // Events before the first time word, in a stream that has one, stay counted as invalid.
  test::write_bytes(dir.file("c.raw"),
                    "% evt 2.0\n% end\n" + words<uint32_t>({0x10000803u, 0x80000001u, 0x10000803u}));
  auto r = open_reader(dir.file("c.raw"));
  EXPECT_EQ(test::read_all(*r).size(), 1u);
  EXPECT_EQ(r->counts().skipped_invalid, 1u);
}

TEST(ShortReads, ShortInputNamesAnEmptyStream) {
  test::TempDir dir;
  test::write_bytes(dir.file("e.csv"), "t_us,x,y,p\n");
  auto r = open_reader(dir.file("e.csv"));
  EXPECT_TRUE(test::read_all(*r).empty());
  EXPECT_EQ(short_input(*r), dir.file("e.csv") + ": no event read (nothing skipped)");
  test::write_bytes(dir.file("o.csv"), "t_us,x,y,p\n5,1,1,1\n4,1,1,1\n");
  ReaderOptions skip;
  skip.policy = BadDataPolicy::SkipAndCount;
  r = open_reader(dir.file("o.csv"), skip);
  EXPECT_EQ(test::read_all(*r).size(), 1u);
  EXPECT_EQ(short_input(*r), "");
}

}  // namespace
}  // namespace edflow::io
