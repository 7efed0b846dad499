// jAER AEDAT 2.0: the DAVIS346 address layout with jAER's flips, timestamp
// wrap, skipped APS/IMU/special words, chips, bad input, and the round trip.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstring>

#include "tests/io/io_test_util.h"

namespace edflow::io {
namespace {

using test::read_all;

using test::error_of;

std::string record(uint32_t addr, uint32_t ts) {
  uint32_t be[2] = {__builtin_bswap32(addr), __builtin_bswap32(ts)};
  return std::string(reinterpret_cast<const char*>(be), 8);
}

uint32_t davis(uint32_t rx, uint32_t ry, uint32_t pol) { return (ry << 22) | (rx << 12) | (pol << 11); }

const std::string kHeader346 = "#!AER-DAT2.0\r\n# AEChip: eu.seebetter.ini.chips.davis.Davis346B\r\n";

TEST(Aedat2, DavisLayoutFlipsAndSkipsNonDvs) {
  test::TempDir dir;
  std::string body = record(davis(345, 259, 1), 10)         // raw corner -> image (0,0), ON
                     + record(0x80000000u | 5, 11)          // APS sample
                     + record(0x80000C00u, 12)              // IMU word
                     + record(davis(0, 0, 0) | 0x400u, 13)  // special event
                     + record(davis(0, 0, 0), 14);          // raw origin -> image (345,259), OFF
  test::write_bytes(dir.file("a.aedat"), kHeader346 + body);
  auto r = open_reader(dir.file("a.aedat"));
  EXPECT_EQ(r->info().format, Format::Aedat2);
  EXPECT_EQ(r->info().chip, "DAVIS346");
  EXPECT_EQ(r->info().width, 346);
  auto ev = test::read_all(*r);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0], (Event{10, 0, 0, 1}));
  EXPECT_EQ(ev[1], (Event{14, 345, 259, 0}));
  EXPECT_EQ(r->counts().skipped_non_dvs, 3u);
}

TEST(Aedat2, LfHeaderAndTimestampWrap) {
  test::TempDir dir;
  std::string f = "#!AER-DAT2.0\n# AEChip: Davis346B\n# created by hand\n" +
                  record(davis(1, 1, 1), 0xFFFFFFF0u) + record(davis(1, 1, 1), 0x00000005u) +
                  record(davis(1, 1, 1), 0x00000009u);
  test::write_bytes(dir.file("w.aedat"), f);
  auto ev = read_all(dir.file("w.aedat"));
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[0].t_us, 0xFFFFFFF0ll);
  EXPECT_EQ(ev[1].t_us, 0x100000005ll);
  EXPECT_EQ(ev[2].t_us, 0x100000009ll);
}

TEST(Aedat2, FirstRecordStartingWithAHashIsData) {
  test::TempDir dir;
  // Raw y = 140 puts 0x23 ('#') in the record's first byte.
  ASSERT_EQ(davis(5, 140, 1) >> 24, uint32_t{'#'});
  test::write_bytes(dir.file("h.aedat"),
                    kHeader346 + record(davis(5, 140, 1), 7) + record(davis(6, 140, 1), 8));
  EXPECT_EQ(read_all(dir.file("h.aedat")), (std::vector<Event>{{7, 340, 119, 1}, {8, 339, 119, 1}}));
}

TEST(Aedat2, Dvs128AndChipOverride) {
  test::TempDir dir;
  // DVS128: y 14..8, x 7..1, bit 0 set = OFF.
  std::string f = "#!AER-DAT2.0\r\n# AEChip: ch.unizh.ini.jaer.chip.retina.DVS128\r\n" +
                  record((10u << 8) | (20u << 1) | 1u, 5) + record(0x8000u, 6);
  test::write_bytes(dir.file("d.aedat"), f);
  auto r = open_reader(dir.file("d.aedat"));
  auto ev = test::read_all(*r);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0], (Event{5, 107, 117, 0}));
  EXPECT_EQ(r->counts().skipped_non_dvs, 1u);
  // Without a chip line: an error that says what to do, unless given one.
  test::write_bytes(dir.file("n.aedat"), "#!AER-DAT2.0\r\n" + record(davis(1, 2, 1), 5));
  EXPECT_NE(error_of(dir.file("n.aedat")).find("unknown chip ''"), std::string::npos);
  ReaderOptions o;
  o.chip = "DAVIS240";
  auto ev240 = read_all(dir.file("n.aedat"), o);
  ASSERT_EQ(ev240.size(), 1u);
  EXPECT_EQ(ev240[0], (Event{5, 238, 177, 1}));
}

TEST(Aedat2, BadInputNamesTheOffset) {
  test::TempDir dir;
  const size_t h = kHeader346.size();
  test::write_bytes(dir.file("m.aedat"), "#!AER-DAT3.1\r\n");
  ReaderOptions a2;
  a2.format = Format::Aedat2;
  EXPECT_NE(error_of(dir.file("m.aedat"), a2).find("offset 0: wrong magic"), std::string::npos);
  test::write_bytes(dir.file("t.aedat"), kHeader346 + record(davis(1, 1, 1), 5) + "abc");
  EXPECT_NE(
      error_of(dir.file("t.aedat")).find(fmt::format("offset {}: truncated: the last record has 3", h + 8)),
      std::string::npos);
  test::write_bytes(dir.file("x.aedat"),
                    kHeader346 + record(davis(1, 1, 1), 5) + record(davis(400, 1, 1), 6));
  EXPECT_NE(
      error_of(dir.file("x.aedat"))
          .find(fmt::format("offset {}: event at raw x=400 y=1 (t=6 us) is outside the 346x260", h + 8)),
      std::string::npos)
      << error_of(dir.file("x.aedat"));
  test::write_bytes(dir.file("b.aedat"),
                    kHeader346 + record(davis(1, 1, 1), 500) + record(davis(1, 1, 1), 400));
  EXPECT_NE(error_of(dir.file("b.aedat")).find(fmt::format("offset {}: timestamp goes backwards", h + 8)),
            std::string::npos);
  ReaderOptions skip;
  skip.policy = BadDataPolicy::SkipAndCount;
  auto r = open_reader(dir.file("b.aedat"), skip);
  EXPECT_EQ(test::read_all(*r).size(), 1u);
  EXPECT_EQ(r->counts().skipped_time_backwards, 1u);
}

TEST(Aedat2, RoundTripOfTheSampleRecording) {
  test::TempDir dir;
  auto in = open_reader(test::shared("data/davis346-sample.aedat4"));
  auto ev = test::read_all(*in);
  auto w = open_writer(dir.file("rt.aedat"), in->info());
  w->write(ev);
  w->close();
  std::string bytes = test::read_bytes(dir.file("rt.aedat"));
  EXPECT_TRUE(bytes.starts_with("#!AER-DAT2.0\r\n"));
  EXPECT_NE(bytes.find("# AEChip: eu.seebetter.ini.chips.davis.Davis346B\r\n"), std::string::npos);
  // The first record, by hand: flipped coordinates, polarity bit 11.
  const Event& e = ev[0];
  std::string first = record(davis(345 - e.x, 259 - e.y, e.p), static_cast<uint32_t>(e.t_us));
  EXPECT_EQ(bytes.substr(bytes.size() - 8 * ev.size(), 8), first);
  // AEDAT 4.0 timestamps are since 1970 (> 2^32 us): they come back wrapped.
  auto back = read_all(dir.file("rt.aedat"));
  ASSERT_EQ(back.size(), ev.size());
  const int64_t shift = ev[0].t_us - back[0].t_us;
  EXPECT_EQ(shift % (int64_t{1} << 32), 0);
  for (size_t i = 0; i < ev.size(); ++i) {
    Event b = back[i];
    b.t_us += shift;
    ASSERT_EQ(b, ev[i]) << i;
  }
}

TEST(Aedat2, WriterRejectsEventsOutsideTheChip) {
  test::TempDir dir;
  StreamInfo info;
  info.width = 346;
  info.height = 260;
  auto w = open_writer(dir.file("o.aedat"), info, Format::Aedat2);
  std::vector<Event> ev{{1, 346, 0, 1}};
  EXPECT_THROW(w->write(ev), FormatError);
  info.width = 300;
  EXPECT_THROW(open_writer(dir.file("p.aedat"), info, Format::Aedat2), FormatError);
}

}  // namespace
}  // namespace edflow::io
