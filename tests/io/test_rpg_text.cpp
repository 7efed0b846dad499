// RPG text: size line, seconds to microseconds, bad lines by number, gzip,
// and the writer's exact round trip.
#include <gtest/gtest.h>

#include "tests/io/io_test_util.h"

namespace edflow::io {
namespace {

using test::read_all;

using test::error_of;

TEST(RpgText, SizeLineAndSeconds) {
  test::TempDir dir;
  test::write_bytes(dir.file("e.txt"),
                    "240 180\n0.003811000 96 133 0\n0.003820001\t127 171 1\r\n\n1.5 0 0 1");
  auto r = open_reader(dir.file("e.txt"));
  EXPECT_EQ(r->info().format, Format::RpgText);
  EXPECT_EQ(r->info().width, 240);
  EXPECT_EQ(r->info().height, 180);
  auto ev = test::read_all(*r);
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[0], (Event{3811, 96, 133, 0}));
  EXPECT_EQ(ev[1], (Event{3820, 127, 171, 1}));
  EXPECT_EQ(ev[2], (Event{1500000, 0, 0, 1}));
}

TEST(RpgText, WithoutSizeLineTheFirstLineIsAnEvent) {
  test::TempDir dir;
  test::write_bytes(dir.file("e.txt"), "0.5 1 2 1\n0.6 3 4 0\n");
  auto r = open_reader(dir.file("e.txt"));
  EXPECT_EQ(r->info().width, 0);
  EXPECT_EQ(test::read_all(*r, 1), (std::vector<Event>{{500000, 1, 2, 1}, {600000, 3, 4, 0}}));
}

TEST(RpgText, BadLinesNameTheirNumber) {
  test::TempDir dir;
  test::write_bytes(dir.file("a.txt"), "10 10\n0.1 1 2 1\n0.2 1 2\n");
  EXPECT_NE(error_of(dir.file("a.txt")).find("line 3: expected `t x y p`"), std::string::npos);
  test::write_bytes(dir.file("b.txt"), "10 10\n0.1 1 2 1\n0.2 11 2 1\n");
  EXPECT_NE(error_of(dir.file("b.txt")).find("line 3: event at x=11 y=2 is outside the 10x10 sensor"),
            std::string::npos);
  test::write_bytes(dir.file("c.txt"), "0.3 1 2 1\n0.2 1 2 1\n");
  EXPECT_NE(error_of(dir.file("c.txt")).find("line 2: timestamp goes backwards: 200000 us after 300000 us"),
            std::string::npos);
  test::write_bytes(dir.file("d.txt"), "0.3 1 2 2\n");
  EXPECT_NE(error_of(dir.file("d.txt")).find("line 1: polarity must be 0 or 1"), std::string::npos);
  ReaderOptions skip;
  skip.policy = BadDataPolicy::SkipAndCount;
  auto r = open_reader(dir.file("c.txt"), skip);
  EXPECT_EQ(test::read_all(*r).size(), 1u);
  EXPECT_EQ(r->counts().skipped_time_backwards, 1u);
}

TEST(RpgText, RoundTripPlainAndGzip) {
  test::TempDir dir;
  auto in = open_reader(test::shared("data/davis346-sample.aedat4"));
  auto ev = test::read_all(*in);
  for (const char* name : {"rt.txt", "rt.txt.gz"}) {
    auto w = open_writer(dir.file(name), in->info());
    w->write(ev);
    w->close();
    auto r = open_reader(dir.file(name));
    EXPECT_EQ(r->info().format, Format::RpgText);
    EXPECT_EQ(r->info().width, 346);
    EXPECT_EQ(test::read_all(*r), ev) << name;
  }
  EXPECT_TRUE(test::read_bytes(dir.file("rt.txt")).starts_with("346 260\n"));
}

}  // namespace
}  // namespace edflow::io
