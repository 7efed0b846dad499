// Prophesee EVT 3.0, EVT 2.0 and DAT: hand-made words pin the encodings as
// Prophesee documents them; round trips through the writers; bad input.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstring>
#include <tuple>
#include <utility>

#include "io/detect.h"
#include "tests/io/io_test_util.h"

namespace edflow::io {
namespace {

using test::read_all;

using test::error_of;

template <typename T>
std::string words(std::initializer_list<T> w) {
  std::string out(w.size() * sizeof(T), '\0');
  std::memcpy(out.data(), std::data(w), out.size());
  return out;
}

const std::string kEvt3Header =
    "% camera_integrator_name Prophesee\n% evt 3.0\n% format EVT3;height=720;width=1280\n% end\n";

TEST(Evt3, DocumentedWordsDecode) {
  test::TempDir dir;
  std::string body = words<uint16_t>({
      0x2001,          // event before any time: no time base, counted invalid
      0x8001, 0x6005,  // time = 1 << 12 | 5 = 4101 us
      0x000A,          // y = 10
      0x2803,          // single event x = 3, ON
      0x3010,          // vector base x = 16, OFF
      0x4005,          // VECT_12 bits 0 and 2: x = 16, 18; base becomes 28
      0x5001,          // VECT_8 bit 0: x = 28
      0xA001,          // external trigger
      0x6007, 0x2804,  // t = 4103, x = 4 ON
  });
  test::write_bytes(dir.file("a.bin"), kEvt3Header + body);
  auto r = open_reader(dir.file("a.bin"));
  EXPECT_EQ(r->info().format, Format::Evt3);
  EXPECT_EQ(r->info().width, 1280);
  EXPECT_EQ(r->info().height, 720);
  // Batches of 1 then 5: through the staging buffer and around it.
  std::vector<Event> ev(1);
  ASSERT_EQ(r->read(ev), 1u);
  EXPECT_EQ(r->counts().events, 1u);
  auto rest = test::read_all(*r, 5);
  ev.insert(ev.end(), rest.begin(), rest.end());
  std::vector<Event> expect{
      {4101, 3, 10, 1}, {4101, 16, 10, 0}, {4101, 18, 10, 0}, {4101, 28, 10, 0}, {4103, 4, 10, 1}};
  EXPECT_EQ(ev, expect);
  EXPECT_EQ(r->counts().events, 5u);
  EXPECT_EQ(r->counts().triggers, 1u);
  EXPECT_EQ(r->counts().skipped_invalid, 1u);
}

TEST(Evt3, TimeHighWraps) {
  test::TempDir dir;
  test::write_bytes(dir.file("w.raw"),
                    kEvt3Header + words<uint16_t>({0x8FFF, 0x6FFF, 0x0001, 0x2001, 0x8000, 0x6001, 0x2002}));
  auto ev = read_all(dir.file("w.raw"));
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].t_us, (1 << 24) - 1);
  EXPECT_EQ(ev[1].t_us, (1 << 24) + 1);
}

TEST(Evt3, HeaderWithoutEndLineAndAPercentFirstByte) {
  test::TempDir dir;
  // TIME_HIGH 0x025 is stored as the bytes 25 80: a '%' right after the header.
  test::write_bytes(dir.file("p.raw"),
                    "% evt 3.0\n% geometry 64x64\n" + words<uint16_t>({0x8025, 0x0003, 0x2801}));
  EXPECT_EQ(read_all(dir.file("p.raw")), (std::vector<Event>{{0x25 << 12, 1, 3, 1}}));
}

TEST(Evt3, BadInput) {
  test::TempDir dir;
  const size_t h = kEvt3Header.size();
  test::write_bytes(dir.file("r.raw"), kEvt3Header + words<uint16_t>({0x8001, 0x9123}));
  EXPECT_NE(error_of(dir.file("r.raw")).find(fmt::format("offset {}: reserved EVT 3.0 word type 0x9", h + 2)),
            std::string::npos);
  test::write_bytes(dir.file("t.raw"), kEvt3Header + words<uint16_t>({0x8001}) + "x");
  EXPECT_NE(error_of(dir.file("t.raw")).find(fmt::format("offset {}: truncated", h + 2)), std::string::npos);
  test::write_bytes(dir.file("o.raw"), kEvt3Header + words<uint16_t>({0x8001, 0x0002, 0x2000 | 1300}));
  EXPECT_NE(error_of(dir.file("o.raw")).find("x=1300 y=2 is outside the 1280x720 sensor"), std::string::npos);
  test::write_bytes(dir.file("b.raw"),
                    kEvt3Header + words<uint16_t>({0x8002, 0x0002, 0x2001, 0x8001, 0x2001}));
  EXPECT_NE(error_of(dir.file("b.raw")).find(fmt::format("offset {}: timestamp goes backwards", h + 8)),
            std::string::npos);
  test::write_bytes(dir.file("e.raw"), "% evt 2.0\n% end\n");
  ReaderOptions evt3;
  evt3.format = Format::Evt3;
  EXPECT_NE(error_of(dir.file("e.raw"), evt3).find("declares 'evt2'"), std::string::npos);
}

std::vector<Event> golden_square() { return read_all(test::shared("golden/synthetic_square.events.csv.gz")); }

StreamInfo davis346() {
  StreamInfo i;
  i.width = 346;
  i.height = 260;
  return i;
}

void round_trip(Format f, const std::string& name, const std::vector<Event>& ev) {
  test::TempDir dir;
  auto w = open_writer(dir.file(name), davis346(), f);
  for (size_t i = 0; i < ev.size(); i += 4096)
    w->write(std::span<const Event>(ev).subspan(i, std::min<size_t>(4096, ev.size() - i)));
  w->close();
  EXPECT_EQ(detect_format(dir.file(name)), f);
  auto r = open_reader(dir.file(name));
  EXPECT_EQ(r->info().width, 346);
  EXPECT_EQ(r->info().height, 260);
  auto back = test::read_all(*r);
  ASSERT_EQ(back.size(), ev.size());
  for (size_t i = 0; i < ev.size(); ++i) ASSERT_EQ(back[i], ev[i]) << i;
}

// Events decoded before an error reach the caller, the error after them,
// whatever the batch size: a request for fewer than a word's 12 events
// (through the staging buffer) lost all it had staged, and an event outside
// the sensor inside a vector word lost the word's events before it.
std::pair<std::vector<Event>, std::string> read_until_error(const std::string& path, size_t batch) {
  auto r = open_reader(path);
  std::vector<Event> got, buf(batch);
  try {
    while (size_t n = r->read(buf)) got.insert(got.end(), buf.begin(), buf.begin() + static_cast<long>(n));
  } catch (const FormatError& e) {
    return {got, e.what()};
  }
  return {got, "no error"};
}

TEST(Evt3, EventsBeforeAnErrorAreDeliveredInAnyBatchSize) {
  test::TempDir dir;
  // t = 4096, y = 7, 12 events at x = 100..111, then a reserved word type.
  test::write_bytes(dir.file("r.raw"), kEvt3Header + words<uint16_t>({0x8001, 0x0007, 0x3064, 0x4FFF, 0x9123}));
  // The same vector at x = 1275..1286: five inside the 1280-wide sensor.
  test::write_bytes(dir.file("x.raw"), kEvt3Header + words<uint16_t>({0x8001, 0x0007, 0x3000 | 1275, 0x4FFF}));
  for (size_t batch : {1, 5, 11, 12, 13, 4096}) {
    auto [got, err] = read_until_error(dir.file("r.raw"), batch);
    ASSERT_EQ(got.size(), 12u) << "batch " << batch << ": " << err;
    EXPECT_EQ(got[11], (Event{4096, 111, 7, 0}));
    EXPECT_NE(err.find("reserved EVT 3.0 word type 0x9"), std::string::npos) << err;
    std::tie(got, err) = read_until_error(dir.file("x.raw"), batch);
    ASSERT_EQ(got.size(), 5u) << "batch " << batch << ": " << err;
    EXPECT_EQ(got[4], (Event{4096, 1279, 7, 0}));
    EXPECT_NE(err.find("outside the 1280x720 sensor"), std::string::npos) << err;
  }
}

TEST(Evt3, RoundTripWithVectorsAndALongGap) {
  auto ev = golden_square();
  // Rows of neighbours at one time become vector words; a 40 s silence needs
  // repeated TIME_HIGH words to survive the 24-bit wrap.
  int64_t t = ev.back().t_us + 40'000'000;
  for (uint16_t x = 100; x < 130; ++x) ev.push_back({t, x, 7, 1});
  ev.push_back({t + 5, 3, 3, 0});
  round_trip(Format::Evt3, "sq.raw", ev);
}

TEST(Evt2, DocumentedWordsDecodeAndRoundTrip) {
  test::TempDir dir;
  // TIME_HIGH = 2 (t bits 33..6), then CD_ON with t low 5, x 300, y 200.
  std::string body =
      words<uint32_t>({0x10000000u, 0x80000002u, (1u << 28) | (5u << 22) | (300u << 11) | 200u, 0xA0000001u});
  test::write_bytes(dir.file("e.raw"), "% evt 2.0\n% geometry 640x480\n% end\n" + body);
  auto r = open_reader(dir.file("e.raw"));
  EXPECT_EQ(r->info().format, Format::Evt2);
  EXPECT_EQ(test::read_all(*r), (std::vector<Event>{{133, 300, 200, 1}}));
  EXPECT_EQ(r->counts().skipped_invalid, 1u);  // the CD word before any TIME_HIGH
  EXPECT_EQ(r->counts().triggers, 1u);
  round_trip(Format::Evt2, "sq.evt2", golden_square());
}

TEST(Dat, DocumentedRecordsDecodeAndRoundTrip) {
  test::TempDir dir;
  std::string head = "% Data file containing CD events\n% Version 2\n% Width 640\n% Height 480\n";
  std::string body =
      words<uint32_t>({1000u, (1u << 28) | (123u << 14) | 456u, 1010u, (0u << 28) | (479u << 14) | 639u});
  test::write_bytes(dir.file("c.dat"), head + "\x0C\x08" + body);
  auto r = open_reader(dir.file("c.dat"));
  EXPECT_EQ(r->info().format, Format::Dat);
  EXPECT_EQ(r->info().width, 640);
  EXPECT_EQ(test::read_all(*r), (std::vector<Event>{{1000, 456, 123, 1}, {1010, 639, 479, 0}}));
  test::write_bytes(dir.file("t.dat"), head + "\x0C\x10" + body);
  EXPECT_NE(error_of(dir.file("t.dat")).find(fmt::format("offset {}: event size 16", head.size() + 1)),
            std::string::npos);
  test::write_bytes(dir.file("p.dat"), head + "\x0C\x08" + body.substr(0, 12));
  EXPECT_NE(error_of(dir.file("p.dat")).find("truncated: the last record has 4 of its 8 bytes"),
            std::string::npos);
  round_trip(Format::Dat, "sq.dat", golden_square());
}

}  // namespace
}  // namespace edflow::io
