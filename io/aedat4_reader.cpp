// DV AEDAT 4.0: "#!AER-DAT4.0\r\n", a 32-bit length and the IOHeader
// flatbuffer (compression, file-table offset, XML stream description), then
// packets of {int32 stream id, int32 body size, body}. A body is one LZ4 or
// zstd frame (or raw) holding a size-prefixed flatbuffer whose identifier
// names the packet type. Packets end where the FTAB file table begins.
//
// The header's file-table offset is only a hint: packets are read in order
// from the header's end, and a table offset where there is no table (or a
// packet) is noted and read past, so a wrong offset cannot lose events.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/aedat4_generated.h"
#include "io/byte_source.h"
#include "io/decompress.h"
#include "io/detect.h"
#include "io/formats.h"
#include "io/imu_buffer.h"
#include "io/reader_base.h"

namespace edflow::io {

namespace {

namespace fb = edflow::io::aedat4;
constexpr char kMagic[] = "#!AER-DAT4.0\r\n";
constexpr size_t kMagicLen = sizeof(kMagic) - 1;
constexpr size_t kMaxPacketBytes = size_t{1} << 28;  // 256 MiB: no real packet comes near
// Real DV files hold misaligned 64-bit fields (the IOHeader of
// davis346-emlb-demo01.aedat4 has data_table_position at offset 36), so the
// verifier checks bounds but not alignment.
constexpr bool kCheckAlignment = false;

flatbuffers::Verifier verifier_for(const uint8_t* buf, size_t len) {
  return flatbuffers::Verifier(buf, len, 64, 1000000, kCheckAlignment);
}

int32_t le32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return static_cast<int32_t>(v);
}

// A size-prefixed flatbuffer's length: the prefix is unsigned (a prefix of
// 0xfffffffc read as int32 wraps the bounds check to 0 and asks the verifier
// for a 16 EiB buffer); nullopt when data is under 12 bytes (prefix, root
// offset, identifier) or the prefix runs past its end.
std::optional<size_t> flatbuffer_len(std::span<const uint8_t> data) {
  if (data.size() < 12) return std::nullopt;
  uint32_t v;
  std::memcpy(&v, data.data(), 4);
  if (uint64_t{v} + 4 > data.size()) return std::nullopt;
  return size_t{v};
}

// The value of <attr key="KEY" ...>VALUE</attr> inside xml, or "".
std::string attr_value(std::string_view xml, std::string_view key) {
  auto k = xml.find(fmt::format("key=\"{}\"", key));
  if (k == std::string_view::npos) return {};
  auto open = xml.find('>', k), close = xml.find('<', k);
  if (open == std::string_view::npos || close == std::string_view::npos || close < open) return {};
  return std::string(xml.substr(open + 1, close - open - 1));
}

// The streams the XML describes: id -> its section of the XML.
std::map<int32_t, std::string> stream_sections(const std::string& xml) {
  std::map<int32_t, std::string> out;
  const std::string tag = "<node name=\"";
  std::vector<std::pair<int32_t, size_t>> starts;
  for (size_t at = xml.find(tag); at != std::string::npos; at = xml.find(tag, at + 1)) {
    size_t name_end = xml.find('"', at + tag.size());
    std::string name = xml.substr(at + tag.size(), name_end - at - tag.size());
    // A stream node is named by its number and sits directly in outInfo/.
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos || name.size() > 9)
      continue;
    if (xml.find("outInfo/" + name + "/\"", at) > xml.find('>', at)) continue;
    starts.push_back({std::stoi(name), at});
  }
  for (size_t i = 0; i < starts.size(); ++i) {
    size_t end = i + 1 < starts.size() ? starts[i + 1].second : xml.size();
    out[starts[i].first] = xml.substr(starts[i].second, end - starts[i].second);
  }
  return out;
}

class Aedat4Reader final : public ReaderBase {
 public:
  Aedat4Reader(const std::string& path, const ReaderOptions& opts)
      : ReaderBase(Format::Aedat4, path, opts), src_(path), unpack_(read_header()) {
    check_table_hint();
  }

  void fill(std::span<Event> out, size_t& n) override {
    while (n < out.size()) {
      if (next_ == count_ && !next_packet()) break;
      const fb::Event* e = events_ + next_;
      if (e->x() < 0 || e->y() < 0) {
        reject_coordinates(e->x(), e->y(), e->timestamp(), where());
        ++next_;
        continue;
      }
      Event ev{e->timestamp(), static_cast<uint16_t>(e->x()), static_cast<uint16_t>(e->y()),
               static_cast<uint8_t>(e->on() ? 1 : 0)};
      if (accept(ev, where())) out[n++] = ev;
      ++next_;
    }
  }

  size_t take_imu(std::vector<ImuSample>& out) override { return imu_samples_.take(out); }

 private:
  Where where() const { return {Where::PacketEvent, packet_off_, next_}; }

  Codec read_header() {
    std::string magic(kMagicLen, '\0');
    if (src_.size() < kMagicLen + 4) src_.fail(0, "truncated: too short for an AEDAT 4.0 header");
    src_.read_exact(magic.data(), kMagicLen, "the magic");
    if (magic != kMagic)
      src_.fail(0, fmt::format("wrong magic: expected '#!AER-DAT4.0', found '{}'", printable(magic)));
    uint8_t len_bytes[4];
    src_.read_exact(len_bytes, 4, "the header length");
    int32_t len = le32(len_bytes);
    if (len <= 0 || static_cast<uint64_t>(len) > src_.remaining())
      src_.fail(kMagicLen, fmt::format("header length {} does not fit the {}-byte file", len, src_.size()));
    std::vector<uint8_t> hdr(static_cast<size_t>(len));
    src_.read_exact(hdr.data(), hdr.size(), "the IOHeader");
    flatbuffers::Verifier verifier = verifier_for(hdr.data(), hdr.size());
    if (!fb::VerifyIOHeaderBuffer(verifier)) src_.fail(kMagicLen + 4, "corrupt IOHeader flatbuffer");
    const fb::IOHeader* h = fb::GetIOHeader(hdr.data());
    end_ = src_.size();
    table_hint_ = h->data_table_position();
    parse_streams(h->info_node() ? h->info_node()->str() : std::string());
    switch (h->compression()) {
      case fb::CompressionType::NONE:
        return Codec::None;
      case fb::CompressionType::LZ4:
      case fb::CompressionType::LZ4_HIGH:
        return Codec::Lz4;
      case fb::CompressionType::ZSTD:
      case fb::CompressionType::ZSTD_HIGH:
        return Codec::Zstd;
    }
    src_.fail(kMagicLen + 4, fmt::format("unknown compression type {}", static_cast<int>(h->compression())));
  }

  void parse_streams(const std::string& xml) {
    info_.chip = "DV";
    for (auto& [id, section] : stream_sections(xml)) {
      streams_.push_back(id);
      if (attr_value(section, "typeIdentifier") != "EVTS" || event_stream_ >= 0) continue;
      event_stream_ = id;
      std::string w = attr_value(section, "sizeX"), hgt = attr_value(section, "sizeY");
      if (!w.empty() && !hgt.empty()) set_size_from_file(xml_number(w), xml_number(hgt));
      if (std::string source = attr_value(section, "source"); !source.empty()) info_.chip = source;
    }
  }

  uint32_t xml_number(const std::string& text) const {
    uint32_t v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size())
      src_.fail(kMagicLen + 4, fmt::format("the info node gives the sensor size as '{}'", text));
    return v;
  }

  // Decodes packets until one with events; false at the file table or end.
  bool next_packet() {
    for (;;) {
      next_ = count_ = 0;
      if (src_.offset() >= end_) return end_of_packets();
      packet_off_ = src_.offset();
      if (hint_wrong_ && !plausible_packet() &&
          (packet_off_ == static_cast<uint64_t>(table_hint_) || table_at(packet_off_))) {
        if (packet_off_ != static_cast<uint64_t>(table_hint_))
          counts_.notes.push_back(fmt::format("the header puts the file table at offset {}; it is at {}",
                                              table_hint_, packet_off_));
        end_ = packet_off_;
        continue;
      }
      if (end_ - packet_off_ < 8)
        src_.fail(packet_off_,
                  fmt::format("truncated: {} bytes left, a packet header needs 8", end_ - packet_off_));
      uint8_t head[8];
      src_.read_exact(head, 8, "a packet header");
      int32_t stream = le32(head), size = le32(head + 4);
      if (size <= 0 || static_cast<uint64_t>(size) > end_ - src_.offset())
        src_.fail(packet_off_, fmt::format("packet header says {} bytes but only {} remain before {} "
                                           "(truncated file or lying header){}",
                                           size, end_ - src_.offset(),
                                           end_ == src_.size() ? "the end" : "the file table", hint_note_));
      body_.resize(static_cast<size_t>(size));
      src_.read_exact(body_.data(), body_.size(), "a packet body");
      std::span<const uint8_t> data;
      try {
        data = unpack_.run(body_, kMaxPacketBytes);
      } catch (const std::runtime_error& e) {
        src_.fail(packet_off_, fmt::format("packet of stream {}: {}", stream, e.what()));
      }
      if (decode(stream, data)) return true;
    }
  }

  bool known_stream(int32_t stream) const {
    return streams_.empty() || std::find(streams_.begin(), streams_.end(), stream) != streams_.end();
  }

  // True when the packet is an event packet of the event stream.
  bool decode(int32_t stream, std::span<const uint8_t> data) {
    // Size prefix, root offset, 4-byte identifier.
    const std::optional<size_t> prefixed = flatbuffer_len(data);
    if (!prefixed)
      src_.fail(packet_off_, fmt::format("packet of stream {} is too short for its flatbuffer ({} bytes)",
                                         stream, data.size()));
    std::string id(reinterpret_cast<const char*>(data.data()) + 8, 4);
    const uint8_t* buf = data.data() + 4;
    const size_t len = *prefixed;
    flatbuffers::Verifier verifier = verifier_for(buf, len);
    if (!known_stream(stream)) return unknown_stream_packet(stream, id, buf, len);
    if (id == "EVTS" && (event_stream_ < 0 || stream == event_stream_)) {
      if (!verifier.VerifyBuffer<fb::EventPacket>(nullptr))
        src_.fail(packet_off_, fmt::format("corrupt event packet flatbuffer (stream {})", stream));
      event_stream_ = stream;
      auto* elems = flatbuffers::GetRoot<fb::EventPacket>(buf)->elements();
      events_ = elems ? reinterpret_cast<const fb::Event*>(elems->Data()) : nullptr;
      count_ = elems ? elems->size() : 0;
      event_packets_ += count_ > 0;
      return count_ > 0;
    }
    if (id == "FRME") {
      // A DV frame packet is one Frame table (no element vector).
      ++counts_.frames;
      ++counts_.skipped_non_dvs;
      return false;
    }
    if (id == "IMUS") {
      decode_imu(stream, verifier, buf);
      return false;
    }
    if (!verifier.VerifyBuffer<fb::ElementsOnly>(nullptr))
      src_.fail(packet_off_,
                fmt::format("corrupt '{}' packet flatbuffer (stream {})", printable(id), stream));
    auto* elems = flatbuffers::GetRoot<fb::ElementsOnly>(buf)->elements();
    uint64_t n = elems ? elems->size() : 0;
    counts_.skipped_non_dvs += n;
    if (id == "TRIG")
      counts_.triggers += n;
    return false;
  }

  // An IMUS packet: its samples counted, and kept when asked for.
  void decode_imu(int32_t stream, flatbuffers::Verifier& verifier, const uint8_t* buf) {
    if (!verifier.VerifyBuffer<fb::ImuPacket>(nullptr))
      src_.fail(packet_off_, fmt::format("corrupt IMU packet flatbuffer (stream {})", stream));
    const auto* elems = flatbuffers::GetRoot<fb::ImuPacket>(buf)->elements();
    if (!elems) return;
    counts_.skipped_non_dvs += elems->size();
    counts_.imu_samples += elems->size();
    if (!opts_.collect_imu) return;
    for (const fb::ImuSample* m : *elems) {
      ImuSample s;
      s.t_us = m->timestamp();
      s.temperature_c = m->temperature();
      s.accel_g = {m->accelerometer_x(), m->accelerometer_y(), m->accelerometer_z()};
      s.gyro_dps = {m->gyroscope_x(), m->gyroscope_y(), m->gyroscope_z()};
      imu_samples_.push(s);
    }
  }

  // Takes the header's file-table offset when a table is there (it then
  // ends the packets and declares the event count); else reads on past it.
  void check_table_hint() {
    if (table_hint_ < 0) return;
    const auto at = static_cast<uint64_t>(table_hint_);
    if (at >= src_.offset() && table_at(at)) {
      end_ = at;
      return;
    }
    hint_wrong_ = true;
    if (at > src_.size()) {
      hint_note_ =
          fmt::format("; the header puts the file table at offset {}, past the end ({})", at, src_.size());
      counts_.notes.push_back(hint_note_.substr(2) + ": the file is truncated");
    }
  }

  // After a wrong table offset: where the packets stop, and at the offset
  // the header gives, what follows is not a packet of a known stream.
  bool plausible_packet() {
    auto head = src_.peek(8);
    if (head.size() < 8) return false;
    const int32_t stream = le32(head.data()), size = le32(head.data() + 4);
    return (streams_.empty() ? stream >= 0 : known_stream(stream)) && size > 0 &&
           static_cast<uint64_t>(size) <= end_ - src_.offset() - 8;
  }

  // True when a file table (an FTAB flatbuffer, compressed like the packets)
  // fills the file from off; its element counts give the declared events.
  bool table_at(uint64_t off) {
    if (off > src_.size() || src_.size() - off < 12 || src_.size() - off > kMaxPacketBytes) return false;
    const uint64_t back = src_.offset();
    std::vector<uint8_t> raw(12);
    src_.seek(off);
    src_.read_exact(raw.data(), raw.size(), "the file table");
    const uint32_t magic = static_cast<uint32_t>(le32(raw.data()));
    const bool start_ok = unpack_.codec() == Codec::Lz4    ? magic == 0x184D2204u
                          : unpack_.codec() == Codec::Zstd ? magic == 0xFD2FB528u
                                                           : std::memcmp(raw.data() + 8, "FTAB", 4) == 0;
    if (start_ok) {
      raw.resize(src_.size() - off);
      src_.read_exact(raw.data() + 12, raw.size() - 12, "the file table");
    }
    src_.seek(back);
    std::span<const uint8_t> data;
    try {
      if (start_ok) data = unpack_.run(raw, kMaxPacketBytes);
    } catch (const std::runtime_error&) {
      return false;
    }
    const std::optional<size_t> len = flatbuffer_len(data);
    if (!len || std::memcmp(data.data() + 8, "FTAB", 4) != 0) return false;
    flatbuffers::Verifier verifier = verifier_for(data.data() + 4, *len);
    if (!verifier.VerifyBuffer<fb::FileDataTable>(nullptr)) return false;
    declare_events(flatbuffers::GetRoot<fb::FileDataTable>(data.data() + 4));
    return true;
  }

  void declare_events(const fb::FileDataTable* table) {
    if (event_stream_ < 0 || !table->table()) return;
    uint64_t declared = 0;
    for (const fb::FileDataDefinition* d : *table->table())
      if (d->packet_info() && d->packet_info()->stream_id() == event_stream_ && d->num_elements() > 0)
        declared += static_cast<uint64_t>(d->num_elements());
    // DV's own tables leave the counts out (0): then the file declares none.
    if (declared > 0) info_.declared_events = declared;
  }

  // A packet on a stream the header does not describe: skipped and counted;
  // end_of_packets() fails if every event packet was one.
  bool unknown_stream_packet(int32_t stream, const std::string& id, const uint8_t* buf, size_t len) {
    flatbuffers::Verifier verifier = verifier_for(buf, len);
    uint64_t n = 0;
    if (id == "EVTS") {
      ++unknown_event_packets_;
      if (verifier.VerifyBuffer<fb::EventPacket>(nullptr))
        if (auto* e = flatbuffers::GetRoot<fb::EventPacket>(buf)->elements()) n = e->size();
    } else if (id != "FRME" && verifier.VerifyBuffer<fb::ElementsOnly>(nullptr)) {
      if (auto* e = flatbuffers::GetRoot<fb::ElementsOnly>(buf)->elements()) n = e->size();
    }
    ++counts_.unknown_stream_packets;
    counts_.unknown_stream_elements += n;
    if (first_unknown_.empty()) {
      first_unknown_ = fmt::format("stream {} at offset {}", stream, packet_off_);
      first_unknown_off_ = packet_off_;
    }
    return false;
  }

  // The packets are over: say what was found on unknown streams, once.
  bool end_of_packets() {
    if (!counts_.unknown_stream_packets || unknown_reported_) return false;
    unknown_reported_ = true;
    if (event_packets_ == 0 && unknown_event_packets_ > 0)
      src_.fail(
          first_unknown_off_,
          fmt::format("every event packet is on a stream the header does not describe (first: {}; "
                      "{}): no event read",
                      first_unknown_,
                      event_stream_ < 0 ? "the header names no event stream"
                                        : fmt::format("the header's event stream is {}", event_stream_)));
    counts_.notes.push_back(fmt::format(
        "{} packets ({} elements) on streams the header does not describe were skipped (first: {})",
        counts_.unknown_stream_packets, counts_.unknown_stream_elements, first_unknown_));
    return false;
  }

  // Declared before unpack_: read_header() sets them while unpack_ is built.
  ByteSource src_;
  uint64_t end_ = 0;  // where packets stop: the file table or the end
  int64_t table_hint_ = -1;  // the header's file-table offset, -1 if none
  bool hint_wrong_ = false;  // no table there: look for it where packets stop making sense
  std::string hint_note_;    // for truncation messages: what the header said
  int32_t event_stream_ = -1;
  std::vector<int32_t> streams_;  // the stream ids the header describes
  uint64_t event_packets_ = 0;    // non-empty event packets of the event stream
  uint64_t unknown_event_packets_ = 0;
  std::string first_unknown_;  // "stream S at offset O"
  uint64_t first_unknown_off_ = 0;
  bool unknown_reported_ = false;
  Decompressor unpack_;
  std::vector<uint8_t> body_;
  uint64_t packet_off_ = 0;
  const fb::Event* events_ = nullptr;
  size_t count_ = 0, next_ = 0;
  ImuBuffer imu_samples_;
};

}  // namespace

std::unique_ptr<EventReader> make_aedat4_reader(const std::string& path, const ReaderOptions& opts) {
  return std::make_unique<Aedat4Reader>(path, opts);
}

}  // namespace edflow::io
