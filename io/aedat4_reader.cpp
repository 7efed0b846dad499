// DV AEDAT 4.0: "#!AER-DAT4.0\r\n", a 32-bit length and the IOHeader
// flatbuffer (compression, file-table offset, XML stream description), then
// packets of {int32 stream id, int32 body size, body}. A body is one LZ4 or
// zstd frame (or raw) holding a size-prefixed flatbuffer whose identifier
// names the packet type. Packets end where the FTAB file table begins.
#include <fmt/format.h>

#include <charconv>
#include <cstring>
#include <map>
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
      : ReaderBase(Format::Aedat4, path, opts), src_(path), unpack_(read_header()) {}

  size_t read(std::span<Event> out) override {
    size_t n = 0;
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
    counts_.events += n;
    return n;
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
    if (h->data_table_position() >= 0) {
      if (static_cast<uint64_t>(h->data_table_position()) > src_.size())
        src_.fail(kMagicLen + 4, fmt::format("the header puts the file table at offset {}, past the end ({})",
                                             h->data_table_position(), src_.size()));
      end_ = static_cast<uint64_t>(h->data_table_position());
    }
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
      if (src_.offset() >= end_) return false;
      packet_off_ = src_.offset();
      if (end_ - packet_off_ < 8)
        src_.fail(packet_off_,
                  fmt::format("truncated: {} bytes left, a packet header needs 8", end_ - packet_off_));
      uint8_t head[8];
      src_.read_exact(head, 8, "a packet header");
      int32_t stream = le32(head), size = le32(head + 4);
      if (size <= 0 || static_cast<uint64_t>(size) > end_ - src_.offset())
        src_.fail(packet_off_, fmt::format("packet header says {} bytes but only {} remain before {} "
                                           "(truncated file or lying header)",
                                           size, end_ - src_.offset(),
                                           end_ == src_.size() ? "the end" : "the file table"));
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

  // True when the packet is an event packet of the event stream.
  bool decode(int32_t stream, std::span<const uint8_t> data) {
    // Size prefix, root offset, 4-byte identifier.
    if (data.size() < 12 || static_cast<uint64_t>(le32(data.data())) + 4 > data.size())
      src_.fail(packet_off_, fmt::format("packet of stream {} is too short for its flatbuffer ({} bytes)",
                                         stream, data.size()));
    std::string id(reinterpret_cast<const char*>(data.data()) + 8, 4);
    const uint8_t* buf = data.data() + 4;
    size_t len = static_cast<size_t>(le32(data.data()));
    flatbuffers::Verifier verifier = verifier_for(buf, len);
    if (id == "EVTS" && (event_stream_ < 0 || stream == event_stream_)) {
      if (!verifier.VerifyBuffer<fb::EventPacket>(nullptr))
        src_.fail(packet_off_, fmt::format("corrupt event packet flatbuffer (stream {})", stream));
      event_stream_ = stream;
      auto* elems = flatbuffers::GetRoot<fb::EventPacket>(buf)->elements();
      events_ = elems ? reinterpret_cast<const fb::Event*>(elems->Data()) : nullptr;
      count_ = elems ? elems->size() : 0;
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

  // Declared before unpack_: read_header() sets them while unpack_ is built.
  ByteSource src_;
  uint64_t end_ = 0;  // where packets stop: the file table or the end
  int32_t event_stream_ = -1;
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
