// Writes the `i,t_us,x,y,p` table (gzip when the name ends in ".gz"), with
// a `# sensor_size W H` first line when the size is known.
#include <fmt/format.h>

#include "io/formats.h"
#include "io/text_sink.h"

namespace edflow::io {

namespace {

class CsvWriter final : public EventWriter {
 public:
  CsvWriter(const std::string& path, const StreamInfo& info) : sink_(path) {
    if (info.width > 0 && info.height > 0)
      sink_.write(fmt::format("# sensor_size {} {}\n", info.width, info.height));
    sink_.write("i,t_us,x,y,p\n");
  }
  ~CsvWriter() override = default;

  void write(std::span<const Event> events) override {
    buf_.clear();
    for (const Event& e : events)
      fmt::format_to(std::back_inserter(buf_), "{},{},{},{},{}\n", index_++, e.t_us, e.x, e.y, e.p);
    sink_.write({buf_.data(), buf_.size()});
  }
  void close() override { sink_.close(); }

 private:
  TextSink sink_;
  fmt::memory_buffer buf_;
  uint64_t index_ = 0;
};

}  // namespace

std::unique_ptr<EventWriter> make_csv_writer(const std::string& path, const StreamInfo& info) {
  return std::make_unique<CsvWriter>(path, info);
}

}  // namespace edflow::io
