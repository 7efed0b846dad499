// Writes DV AEDAT 4.0: the IOHeader (LZ4, no file table) with an XML info
// node describing one EVTS stream of the sensor's size, then LZ4-framed
// EVTS packets of up to kPacketEvents events, as DV's recorder does. Files
// without a file table are valid: readers walk the packets instead.
#include <fmt/format.h>
#include <lz4frame.h>

#include <vector>

#include "io/aedat4_generated.h"
#include "io/binary_sink.h"
#include "io/formats.h"

namespace edflow::io {

namespace {

namespace fb = edflow::io::aedat4;
constexpr size_t kPacketEvents = 8192;

std::string info_xml(const StreamInfo& info) {
  return fmt::format(
      "<dv version=\"2.0\">\n"
      "    <node name=\"outInfo\" path=\"/mainloop/Recorder/outInfo/\">\n"
      "        <node name=\"0\" path=\"/mainloop/Recorder/outInfo/0/\">\n"
      "            <attr key=\"compression\" type=\"string\">LZ4</attr>\n"
      "            <attr key=\"originalModuleName\" type=\"string\">edflow-vp</attr>\n"
      "            <attr key=\"originalOutputName\" type=\"string\">events</attr>\n"
      "            <attr key=\"typeDescription\" type=\"string\">Array of events (polarity ON/OFF).</attr>\n"
      "            <attr key=\"typeIdentifier\" type=\"string\">EVTS</attr>\n"
      "            <node name=\"info\" path=\"/mainloop/Recorder/outInfo/0/info/\">\n"
      "                <attr key=\"sizeX\" type=\"int\">{}</attr>\n"
      "                <attr key=\"sizeY\" type=\"int\">{}</attr>\n"
      "                <attr key=\"source\" type=\"string\">{}</attr>\n"
      "            </node>\n"
      "        </node>\n"
      "    </node>\n"
      "</dv>\n",
      info.width, info.height, info.chip.empty() ? "EDFLOW-VP" : info.chip);
}

class Aedat4Writer final : public EventWriter {
 public:
  Aedat4Writer(const std::string& path, const StreamInfo& info) : sink_(path) {
    flatbuffers::FlatBufferBuilder b;
    b.Finish(fb::CreateIOHeaderDirect(b, fb::CompressionType::LZ4, -1, info_xml(info).c_str()), "IOHE");
    const uint32_t len = b.GetSize();
    sink_.write("#!AER-DAT4.0\r\n");
    sink_.write(&len, 4);
    sink_.write(b.GetBufferPointer(), len);
    pending_.reserve(kPacketEvents);
  }
  // Without close() (an error on the way) the unfinished file is removed.
  ~Aedat4Writer() override = default;

  void write(std::span<const Event> events) override {
    for (const Event& e : events) {
      if (e.x > 32767 || e.y > 32767)
        throw FormatError(sink_.path(), "",
                          fmt::format("x={} y={} does not fit AEDAT 4.0's int16", e.x, e.y));
      pending_.emplace_back(e.t_us, static_cast<int16_t>(e.x), static_cast<int16_t>(e.y), e.p != 0);
      if (pending_.size() == kPacketEvents) flush();
    }
  }

  void close() override {
    if (closed_) return;
    closed_ = true;
    flush();
    sink_.close();
  }

 private:
  void flush() {
    if (pending_.empty()) return;
    builder_.Clear();
    builder_.FinishSizePrefixed(fb::CreateEventPacketDirect(builder_, &pending_), "EVTS");
    packed_.resize(LZ4F_compressFrameBound(builder_.GetSize(), nullptr));
    const size_t size = LZ4F_compressFrame(packed_.data(), packed_.size(), builder_.GetBufferPointer(),
                                           builder_.GetSize(), nullptr);
    if (LZ4F_isError(size)) throw FormatError(sink_.path(), "", LZ4F_getErrorName(size));
    const int32_t head[2] = {0, static_cast<int32_t>(size)};  // stream 0, body size
    sink_.write(head, 8);
    sink_.write(packed_.data(), size);
    pending_.clear();
  }

  BinarySink sink_;
  std::vector<fb::Event> pending_;
  flatbuffers::FlatBufferBuilder builder_;
  std::vector<char> packed_;
  bool closed_ = false;
};

}  // namespace

std::unique_ptr<EventWriter> make_aedat4_writer(const std::string& path, const StreamInfo& info) {
  return std::make_unique<Aedat4Writer>(path, info);
}

}  // namespace edflow::io
