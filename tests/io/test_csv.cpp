// The CSV event table: the golden files, both header forms, plain and gzip,
// bad rows with their line numbers, and the writer's round trip.
#include <gtest/gtest.h>

#include "io/detect.h"
#include "tests/io/io_test_util.h"

namespace edflow::io {
namespace {

using test::read_all;

using test::error_of;

TEST(Csv, GoldenTablesReadWithTheirCounts) {
  auto r = open_reader(test::shared("golden/synthetic_square.events.csv.gz"));
  EXPECT_EQ(r->info().format, Format::Csv);
  auto ev = test::read_all(*r);
  ASSERT_EQ(ev.size(), 100000u);
  EXPECT_EQ(ev[0], (Event{0, 56, 70, 0}));
  EXPECT_EQ(ev[1], (Event{3, 41, 52, 1}));
}

TEST(Csv, BothHeaderFormsPlainAndGzip) {
  test::TempDir dir;
  test::write_bytes(dir.file("a.csv"), "t_us,x,y,p\r\n5,1,2,1\r\n7,3,4,0\r\n");
  auto ev = read_all(dir.file("a.csv"));
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[1], (Event{7, 3, 4, 0}));
  // Written through the writer as gzip, then detected from content.
  StreamInfo info;
  info.width = 346;
  info.height = 260;
  auto w = open_writer(dir.file("b.csv.gz"), info);
  w->write(ev);
  w->close();
  EXPECT_EQ(detect_format(dir.file("b.csv.gz")), Format::Csv);
  auto r = open_reader(dir.file("b.csv.gz"));
  EXPECT_EQ(r->info().width, 346);
  EXPECT_EQ(test::read_all(*r), ev);
}

TEST(Csv, RoundTripOfAGoldenStream) {
  test::TempDir dir;
  auto ev = read_all(test::shared("golden/davis346_sample.events.csv.gz"));
  ASSERT_EQ(ev.size(), 6676u);
  auto w = open_writer(dir.file("rt.csv"), StreamInfo{});
  for (size_t i = 0; i < ev.size(); i += 1000)
    w->write(std::span<const Event>(ev).subspan(i, std::min<size_t>(1000, ev.size() - i)));
  w->close();
  EXPECT_EQ(read_all(dir.file("rt.csv")), ev);
  // Same bytes as the golden file once decompressed: same layout.
  const std::string start = "i,t_us,x,y,p\n0,0,215,164,1\n1,82,226,160,1\n";
  EXPECT_EQ(test::read_bytes(dir.file("rt.csv")).substr(0, start.size()), start);
}

TEST(Csv, BadRowsNameTheirLine) {
  test::TempDir dir;
  test::write_bytes(dir.file("h.csv"), "time,x,y,p\n1,2,3,1\n");
  ReaderOptions csv;
  csv.format = Format::Csv;
  EXPECT_NE(error_of(dir.file("h.csv"), csv).find("line 1: expected the header"), std::string::npos);
  test::write_bytes(dir.file("r.csv"), "i,t_us,x,y,p\n0,1,2,3,1\n1,2,3\n");
  EXPECT_NE(error_of(dir.file("r.csv")).find("line 3: expected 5 integers"), std::string::npos);
  test::write_bytes(dir.file("p.csv"), "t_us,x,y,p\n1,2,3,7\n");
  EXPECT_NE(error_of(dir.file("p.csv")).find("line 2: polarity must be 0 or 1"), std::string::npos);
  test::write_bytes(dir.file("t.csv"), "t_us,x,y,p\n10,2,3,1\n9,2,3,1\n11,2,3,1\n");
  EXPECT_NE(error_of(dir.file("t.csv")).find("line 3: timestamp goes backwards: 9 us after 10 us"),
            std::string::npos);
  test::write_bytes(dir.file("s.csv"), "# sensor_size 10 10\nt_us,x,y,p\n10,2,3,1\n11,12,3,1\n12,-1,3,1\n");
  EXPECT_NE(error_of(dir.file("s.csv")).find("line 4: event at x=12 y=3 is outside the 10x10 sensor"),
            std::string::npos);
  ReaderOptions skip;
  skip.policy = BadDataPolicy::SkipAndCount;
  auto r = open_reader(dir.file("s.csv"), skip);
  EXPECT_EQ(test::read_all(*r).size(), 1u);
  EXPECT_EQ(r->counts().skipped_out_of_range, 2u);
}

TEST(Csv, TruncatedAndCorruptGzip) {
  test::TempDir dir;
  std::string gz = test::read_bytes(test::shared("golden/davis346_sample.events.csv.gz"));
  test::write_bytes(dir.file("cut.csv.gz"), gz.substr(0, gz.size() / 2));
  std::string err = error_of(dir.file("cut.csv.gz"));
  EXPECT_NE(err.find("cannot decompress"), std::string::npos) << err;
  EXPECT_NE(err.find(": line "), std::string::npos) << err;
  std::string bad = gz;
  for (size_t i = 30000; i < 30100; ++i) bad[i] = static_cast<char>(bad[i] ^ 0x5a);
  test::write_bytes(dir.file("bad.csv.gz"), bad);
  err = error_of(dir.file("bad.csv.gz"));
  EXPECT_NE(err.find(": line "), std::string::npos) << err;
  EXPECT_NE(err.find("cannot decompress"), std::string::npos) << err;
  // Corrupt from the start: detection already names the problem.
  for (size_t i = 20; i < 100; ++i) bad[i] = static_cast<char>(bad[i] ^ 0x5a);
  test::write_bytes(dir.file("bad.csv.gz"), bad);
  err = error_of(dir.file("bad.csv.gz"));
  EXPECT_NE(err.find("offset 0: cannot decompress the file's first bytes"), std::string::npos) << err;
}

// Both sinks (text: CSV; binary: EVT 3.0) open their file the same way: a
// folder that is not there is a FormatError naming the file.
TEST(Csv, WritersIntoAMissingFolderNameTheFile) {
  test::TempDir dir;
  StreamInfo info;
  info.width = 346;
  info.height = 260;
  for (const std::string name : {"no/such/folder/o.csv", "no/such/folder/o.raw"}) {
    const std::string path = dir.file(name);
    try {
      open_writer(path, info, name.ends_with(".raw") ? Format::Evt3 : Format::Csv);
      ADD_FAILURE() << path << ": no error";
    } catch (const FormatError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace edflow::io
