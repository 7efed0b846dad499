// AEDAT 4.0: the two real DAVIS346 recordings (exact counts, events equal to
// the golden tables) and crafted files for every kind of bad input.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <lz4frame.h>
#include <zstd.h>

#include <cstring>
#include <tuple>

#include "io/aedat4_generated.h"
#include "io/decompress.h"
#include "tests/io/io_test_util.h"

namespace edflow::io {
namespace {

using test::read_all;
using test::shared;
namespace fb = aedat4;

void expect_same_as_golden(const std::string& recording, const std::string& golden, size_t expected) {
  auto events = read_all(shared("data/" + recording));
  auto table = read_all(shared("golden/" + golden));
  ASSERT_EQ(events.size(), expected);
  ASSERT_EQ(table.size(), expected);
  const int64_t t0 = events.front().t_us;
  for (size_t i = 0; i < expected; ++i) {
    Event rel = events[i];
    rel.t_us -= t0;
    ASSERT_EQ(rel, table[i]) << "event " << i;
  }
}

TEST(Aedat4, SampleRecordingHasExactCountsAndMatchesGolden) {
  auto r = open_reader(shared("data/davis346-sample.aedat4"));
  EXPECT_EQ(r->info().format, Format::Aedat4);
  EXPECT_EQ(r->info().width, 346);
  EXPECT_EQ(r->info().height, 260);
  auto events = test::read_all(*r);
  EXPECT_EQ(events.size(), 6676u);
  EXPECT_EQ(r->counts().events, 6676u);
  // The data README's other packets: 4 frames, 160 IMU samples, 17 triggers.
  EXPECT_EQ(r->counts().frames, 4u);
  EXPECT_EQ(r->counts().imu_samples, 160u);
  EXPECT_EQ(r->counts().triggers, 17u);
  expect_same_as_golden("davis346-sample.aedat4", "davis346_sample.events.csv.gz", 6676);
}

TEST(Aedat4, EmlbDemoRecordingHasExactCountsAndMatchesGolden) {
  auto r = open_reader(shared("data/davis346-emlb-demo01.aedat4"));
  EXPECT_EQ(test::read_all(*r, 1000).size(), 319512u);
  EXPECT_EQ(r->counts().frames, 13u);
  EXPECT_EQ(r->counts().imu_samples, 510u);
  EXPECT_EQ(r->counts().triggers, 52u);
  expect_same_as_golden("davis346-emlb-demo01.aedat4", "davis346_emlb_demo01.events.csv.gz", 319512);
}

// A small AEDAT 4.0 file built the way DV writes one.
struct Crafted {
  fb::CompressionType compression = fb::CompressionType::LZ4;
  std::vector<std::string> packets;  // each: 8-byte header + body
  int64_t table_at = -1;
  std::string trailer;  // bytes after the packets (a file table)

  static std::string body(const std::vector<fb::Event>& events, fb::CompressionType c) {
    flatbuffers::FlatBufferBuilder b;
    b.FinishSizePrefixed(fb::CreateEventPacketDirect(b, &events), "EVTS");
    std::string raw(reinterpret_cast<const char*>(b.GetBufferPointer()), b.GetSize());
    if (c == fb::CompressionType::NONE) return raw;
    std::string out;
    if (c == fb::CompressionType::ZSTD) {
      out.resize(ZSTD_compressBound(raw.size()));
      out.resize(ZSTD_compress(out.data(), out.size(), raw.data(), raw.size(), 3));
    } else {
      out.resize(LZ4F_compressFrameBound(raw.size(), nullptr));
      out.resize(LZ4F_compressFrame(out.data(), out.size(), raw.data(), raw.size(), nullptr));
    }
    return out;
  }
  static std::string header(int32_t stream, int32_t size) {
    std::string h(8, '\0');
    std::memcpy(h.data(), &stream, 4);
    std::memcpy(h.data() + 4, &size, 4);
    return h;
  }
  void add(const std::vector<fb::Event>& events) {
    std::string b = body(events, compression);
    packets.push_back(header(0, static_cast<int32_t>(b.size())) + b);
  }
  std::string bytes(bool table_after_packets = false) const {
    std::string xml =
        "<dv version=\"2.0\"><node name=\"outInfo\" path=\"/mainloop/Recorder/outInfo/\">"
        "<node name=\"0\" path=\"/mainloop/Recorder/outInfo/0/\">"
        "<attr key=\"typeIdentifier\" type=\"string\">EVTS</attr>"
        "<node name=\"info\" path=\"/mainloop/Recorder/outInfo/0/info/\">"
        "<attr key=\"sizeX\" type=\"int\">346</attr><attr key=\"sizeY\" type=\"int\">260</attr>"
        "</node></node></node></dv>";
    auto build = [&](int64_t table) {
      flatbuffers::FlatBufferBuilder b;
      b.Finish(fb::CreateIOHeaderDirect(b, compression, table, xml.c_str()), "IOHE");
      uint32_t len = b.GetSize();
      std::string out = "#!AER-DAT4.0\r\n";
      out.append(reinterpret_cast<const char*>(&len), 4);
      out.append(reinterpret_cast<const char*>(b.GetBufferPointer()), len);
      return out;
    };
    // flatbuffers leaves out fields at their default (-1), so size the
    // header with a non-default placeholder before filling in the offset.
    std::string head = build(table_after_packets ? 1 : table_at);
    std::string all;
    for (auto& p : packets) all += p;
    if (table_after_packets) head = build(static_cast<int64_t>(head.size() + all.size()));
    return head + all + trailer;
  }
};

std::vector<fb::Event> ramp(int n, int64_t t0 = 1000) {
  std::vector<fb::Event> v;
  for (int i = 0; i < n; ++i) v.emplace_back(t0 + i * 10, int16_t(i % 346), int16_t(i % 260), i % 2 == 0);
  return v;
}

using test::error_of;

TEST(Aedat4, CraftedLz4AndZstdAndRawReadBack) {
  test::TempDir dir;
  for (auto c : {fb::CompressionType::LZ4, fb::CompressionType::ZSTD, fb::CompressionType::NONE}) {
    Crafted f;
    f.compression = c;
    f.add(ramp(100));
    f.add(ramp(50, 5000));
    std::string path = dir.file("c.aedat4");
    test::write_bytes(path, f.bytes());
    auto events = read_all(path);
    ASSERT_EQ(events.size(), 150u);
    EXPECT_EQ(events[3], (Event{1030, 3, 3, 0}));
    EXPECT_EQ(events[149].t_us, 5490);
  }
}

TEST(Aedat4, StopsAtTheFileTable) {
  test::TempDir dir;
  Crafted f;
  f.add(ramp(10));
  f.trailer = "FTAB garbage that is not a packet";
  test::write_bytes(dir.file("t.aedat4"), f.bytes(true));
  EXPECT_EQ(read_all(dir.file("t.aedat4")).size(), 10u);
}

TEST(Aedat4, WrongMagic) {
  test::TempDir dir;
  test::write_bytes(dir.file("m.aedat4"), "#!AER-DAT9.9\r\n0123456789");
  ReaderOptions o;
  o.format = Format::Aedat4;
  EXPECT_NE(error_of(dir.file("m.aedat4"), o).find("offset 0: wrong magic"), std::string::npos);
}

// A cut file: the events of the packets before the cut, then an error that
// names the cut and the file table the header promised.
TEST(Aedat4, TruncatedRealFileNamesTheMissingFileTable) {
  test::TempDir dir;
  std::string bytes = test::read_bytes(shared("data/davis346-sample.aedat4"));
  test::write_bytes(dir.file("cut.aedat4"), bytes.substr(0, bytes.size() / 2));
  auto r = open_reader(dir.file("cut.aedat4"));
  std::vector<Event> buf(1 << 16);
  size_t got = 0;
  std::string err = "no error";
  try {
    while (size_t n = r->read(buf)) got += n;
  } catch (const FormatError& e) {
    err = e.what();
  }
  EXPECT_GT(got, 3000u);
  EXPECT_LT(got, 6676u);
  EXPECT_NE(err.find("(truncated file or lying header); the header puts the file table at offset 428314, "
                     "past the end (214683)"),
            std::string::npos)
      << err;
}

// The header's file-table offset rewritten to the header's end: was 0 of
// 6,676 events with exit 0. The offset is a hint; packets are read in order.
TEST(Aedat4, WrongFileTableOffsetLosesNoEvent) {
  test::TempDir dir;
  std::string bytes = test::read_bytes(shared("data/davis346-sample.aedat4"));
  int32_t len = 0;
  std::memcpy(&len, bytes.data() + 14, 4);
  // The header starts at offset 18, not aligned for its own fields: the
  // flatbuffer is read from an aligned copy, and its offset applied to the file.
  const std::vector<uint8_t> header(bytes.begin() + 18, bytes.begin() + 18 + len);
  const auto* h = fb::GetIOHeader(header.data());
  const uint8_t* field =
      reinterpret_cast<const flatbuffers::Table*>(h)->GetAddressOf(fb::IOHeader::VT_DATA_TABLE_POSITION);
  ASSERT_NE(field, nullptr);
  const int64_t header_end = 18 + len;
  std::memcpy(bytes.data() + 18 + (field - header.data()), &header_end, 8);
  test::write_bytes(dir.file("w.aedat4"), bytes);
  auto r = open_reader(dir.file("w.aedat4"));
  EXPECT_EQ(test::read_all(*r).size(), 6676u);
  ASSERT_EQ(r->counts().notes.size(), 1u);
  EXPECT_EQ(r->counts().notes[0], "the header puts the file table at offset 3122; it is at 428314");
  EXPECT_EQ(short_input(*r), "");
}

// An LZ4 file table listing packets of stream 0 with their element counts.
std::string file_table(const std::vector<int64_t>& counts) {
  flatbuffers::FlatBufferBuilder b;
  std::vector<flatbuffers::Offset<fb::FileDataDefinition>> defs;
  for (int64_t n : counts) {
    fb::PacketHeader head(0, 0);
    defs.push_back(fb::CreateFileDataDefinition(b, 0, &head, n, 0, 0));
  }
  b.FinishSizePrefixed(fb::CreateFileDataTableDirect(b, &defs), "FTAB");
  std::string out(LZ4F_compressFrameBound(b.GetSize(), nullptr), '\0');
  out.resize(LZ4F_compressFrame(out.data(), out.size(), b.GetBufferPointer(), b.GetSize(), nullptr));
  return out;
}

// The emlb table counts its elements, the sample's leaves them out (0); a
// stream with fewer events than its table declares is short.
TEST(Aedat4, FileTableDeclaresTheEventCount) {
  auto r = open_reader(shared("data/davis346-emlb-demo01.aedat4"));
  EXPECT_EQ(r->info().declared_events, 319512u);
  r = open_reader(shared("data/davis346-sample.aedat4"));
  EXPECT_FALSE(r->info().declared_events.has_value());
  EXPECT_TRUE(r->counts().notes.empty());
  test::TempDir dir;
  Crafted f;
  f.add(ramp(5));
  f.trailer = file_table({10});
  test::write_bytes(dir.file("d.aedat4"), f.bytes(true));
  r = open_reader(dir.file("d.aedat4"));
  EXPECT_EQ(r->info().declared_events, 10u);
  EXPECT_EQ(test::read_all(*r).size(), 5u);
  EXPECT_EQ(short_input(*r),
            dir.file("d.aedat4") + ": read 5 of the 10 events the file declares (nothing skipped)");
}

// Event packets only on a stream the header does not describe: was "0
// events", exit 0. With the described stream present they are skipped and
// counted.
TEST(Aedat4, PacketsOnAnUnknownStream) {
  test::TempDir dir;
  Crafted f;
  f.add(ramp(5));
  f.packets[0].replace(0, 4, Crafted::header(7, 0).substr(0, 4));
  std::string bytes = f.bytes();
  test::write_bytes(dir.file("u.aedat4"), bytes);
  const size_t at = bytes.size() - f.packets[0].size();
  std::string err = error_of(dir.file("u.aedat4"));
  EXPECT_NE(err.find(fmt::format("offset {}: every event packet is on a stream the header does not describe "
                                 "(first: stream 7 at offset {}; the header's event stream is 0)",
                                 at, at)),
            std::string::npos)
      << err;
  f.add(ramp(3, 9000));
  test::write_bytes(dir.file("k.aedat4"), f.bytes());
  auto r = open_reader(dir.file("k.aedat4"));
  EXPECT_EQ(test::read_all(*r).size(), 3u);
  EXPECT_EQ(r->counts().unknown_stream_packets, 1u);
  EXPECT_EQ(r->counts().unknown_stream_elements, 5u);
  ASSERT_EQ(r->counts().notes.size(), 1u);
  EXPECT_NE(r->counts().notes[0].find("1 packets (5 elements) on streams the header does not describe"),
            std::string::npos);
}

// A frame that declares more than the cap is refused before its buffer is
// allocated (the issue: 408 MB taken before the 256 MiB cap refused it).
TEST(Decompressor, DeclaredSizeIsCheckedBeforeAllocating) {
  const std::string zeros(4 << 20, '\0');
  LZ4F_preferences_t prefs{};
  prefs.frameInfo.contentSize = zeros.size();
  std::vector<uint8_t> lz4(LZ4F_compressFrameBound(zeros.size(), &prefs));
  lz4.resize(LZ4F_compressFrame(lz4.data(), lz4.size(), zeros.data(), zeros.size(), &prefs));
  std::vector<uint8_t> zstd(ZSTD_compressBound(zeros.size()));
  zstd.resize(ZSTD_compress(zstd.data(), zstd.size(), zeros.data(), zeros.size(), 3));
  for (auto [codec, frame, name] :
       {std::tuple{Codec::Lz4, &lz4, "LZ4"}, std::tuple{Codec::Zstd, &zstd, "zstd"}}) {
    Decompressor d(codec);
    try {
      d.run(*frame, size_t{1} << 20);
      ADD_FAILURE() << name << ": no error";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), fmt::format("{} frame declares 4194304 decompressed bytes, more than "
                                                   "the 1048576 a packet may have",
                                                   name));
    }
    EXPECT_LE(d.buffer_bytes(), size_t{64} << 10) << name;
    // Under the cap it decodes, into a buffer of the declared size.
    EXPECT_EQ(d.run(*frame, size_t{8} << 20).size(), zeros.size()) << name;
    EXPECT_EQ(d.buffer_bytes(), zeros.size()) << name;
  }
}

TEST(Aedat4, TruncatedPacketReportsItsOffset) {
  test::TempDir dir;
  Crafted f;
  f.add(ramp(10));
  f.add(ramp(10, 9000));
  std::string bytes = f.bytes();
  test::write_bytes(dir.file("cut.aedat4"), bytes.substr(0, bytes.size() - 5));
  size_t second = bytes.size() - f.packets[1].size();
  std::string err = error_of(dir.file("cut.aedat4"));
  EXPECT_NE(err.find(fmt::format("offset {}: packet header says", second)), std::string::npos) << err;
  EXPECT_NE(err.find("(truncated file or lying header)"), std::string::npos) << err;
  // Cut inside the second packet's 8-byte header.
  test::write_bytes(dir.file("cut2.aedat4"), bytes.substr(0, second + 3));
  err = error_of(dir.file("cut2.aedat4"));
  EXPECT_NE(err.find(fmt::format("offset {}: truncated: 3 bytes left", second)), std::string::npos) << err;
}

TEST(Aedat4, CorruptCompressedPacket) {
  test::TempDir dir;
  Crafted f;
  f.add(ramp(10));
  std::string bad = "not an lz4 frame at all";
  f.packets.push_back(Crafted::header(0, static_cast<int32_t>(bad.size())) + bad);
  test::write_bytes(dir.file("z.aedat4"), f.bytes());
  std::string err = error_of(dir.file("z.aedat4"));
  EXPECT_NE(err.find("corrupt LZ4 data"), std::string::npos) << err;
}

TEST(Aedat4, LyingPacketSize) {
  test::TempDir dir;
  Crafted f;
  f.add(ramp(10));
  f.packets[0].replace(4, 4, Crafted::header(0, 1 << 30).substr(4));
  test::write_bytes(dir.file("l.aedat4"), f.bytes());
  std::string err = error_of(dir.file("l.aedat4"));
  EXPECT_NE(err.find("packet header says 1073741824 bytes"), std::string::npos) << err;
}

// The flatbuffer's own size prefix is unsigned: 0xfffffffc read as int32
// wrapped the bounds check to 0 and aborted inside flatbuffers' Verifier
// (found by fuzz_reader_aedat4; its input is in fuzz/crashes/).
TEST(Aedat4, FlatbufferSizePrefixThatWrapsIsAnError) {
  test::TempDir dir;
  Crafted f;
  f.compression = fb::CompressionType::NONE;
  f.add(ramp(10));
  f.add(ramp(10, 9000));
  const uint32_t wraps = 0xfffffffcu;
  f.packets[1].replace(8, 4, std::string(reinterpret_cast<const char*>(&wraps), 4));
  test::write_bytes(dir.file("w.aedat4"), f.bytes());
  std::string err = error_of(dir.file("w.aedat4"));
  EXPECT_NE(err.find("packet of stream 0 is too short for its flatbuffer"), std::string::npos) << err;
}

TEST(Aedat4, OutOfSensorAndBackwardsEventsStopOrAreCounted) {
  test::TempDir dir;
  Crafted f;
  auto ev = ramp(10);
  ev[4] = fb::Event(1041, 400, 10, true);  // x outside 346
  ev[7] = fb::Event(5, 1, 1, true);        // earlier than event 6
  f.add(ev);
  test::write_bytes(dir.file("b.aedat4"), f.bytes());
  std::string err = error_of(dir.file("b.aedat4"));
  EXPECT_NE(err.find("event 4: event at x=400 y=10 is outside the 346x260 sensor"), std::string::npos) << err;
  ReaderOptions skip;
  skip.policy = BadDataPolicy::SkipAndCount;
  auto r = open_reader(dir.file("b.aedat4"), skip);
  EXPECT_EQ(read_all(*r).size(), 8u);
  EXPECT_EQ(r->counts().skipped_out_of_range, 1u);
  EXPECT_EQ(r->counts().skipped_time_backwards, 1u);
  ReaderOptions wide = skip;
  wide.width = 640;
  wide.policy = BadDataPolicy::Stop;
  EXPECT_NE(
      error_of(dir.file("b.aedat4"), wide).find("event 7: timestamp goes backwards: 5 us after 1060 us"),
      std::string::npos);
}

TEST(Aedat4, WriterRoundTripOfTheEmlbRecording) {
  test::TempDir dir;
  auto in = open_reader(shared("data/davis346-emlb-demo01.aedat4"));
  auto ev = test::read_all(*in);
  auto w = open_writer(dir.file("rt.aedat4"), in->info());
  for (size_t i = 0; i < ev.size(); i += 5000)
    w->write(std::span<const Event>(ev).subspan(i, std::min<size_t>(5000, ev.size() - i)));
  w->close();
  auto r = open_reader(dir.file("rt.aedat4"));
  EXPECT_EQ(r->info().width, 346);
  EXPECT_EQ(r->info().height, 260);
  EXPECT_EQ(test::read_all(*r), ev);
}

}  // namespace
}  // namespace edflow::io
