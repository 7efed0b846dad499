// One event-file reader under libFuzzer: EDFLOW_FUZZ_FORMAT names it as
// the command line does ("aedat4", "txt", ...; "auto": detection by
// content, as `run --input` does). The reader's promises (event_stream.h,
// reader_base.h) are checked on every input, under both bad-data policies:
// it ends, or throws FormatError; never another exception; the events it
// hands out lie on the sensor it reports, carry polarity 0 or 1, come in
// time order, and are the number its counts say.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz/fuzz_input.h"
#include "io/event_stream.h"

namespace {

using edflow::Event;
using edflow::fuzz::broken;
namespace io = edflow::io;

std::string where(const io::EventReader& r, uint64_t index) {
  return "event " + std::to_string(index) + " of a " + io::to_string(r.info().format) + " stream";
}

void check(const io::EventReader& r, const Event& e, uint64_t index, int64_t last_t) {
  const auto& info = r.info();
  if (info.width > 0 && info.height > 0 && (e.x >= info.width || e.y >= info.height))
    broken(where(r, index) + " at x=" + std::to_string(e.x) + " y=" + std::to_string(e.y) +
           " is outside the " + std::to_string(info.width) + "x" + std::to_string(info.height) +
           " sensor");
  if (e.p > 1) broken(where(r, index) + " has polarity " + std::to_string(e.p));
  if (e.t_us < last_t)
    broken(where(r, index) + " goes back in time: " + std::to_string(e.t_us) + " us after " +
           std::to_string(last_t) + " us");
}

void read_through(const std::string& path, io::BadDataPolicy policy) {
  io::ReaderOptions opts;
  opts.policy = policy;
  const std::string format = EDFLOW_FUZZ_FORMAT;
  if (format != "auto") opts.format = io::parse_format(format);
  try {
    auto reader = io::open_reader(path, opts);
    std::vector<Event> batch(257);  // odd size: batches end mid-packet
    uint64_t total = 0;
    int64_t last_t = INT64_MIN;
    while (size_t n = reader->read(batch)) {
      if (n > batch.size()) broken("read() returned more events than asked for");
      for (size_t i = 0; i < n; ++i, ++total) {
        check(*reader, batch[i], total, last_t);
        last_t = batch[i].t_us;
      }
    }
    if (reader->counts().events != total)
      broken("counts().events is " + std::to_string(reader->counts().events) + " but " +
             std::to_string(total) + " events were read");
  } catch (const io::FormatError&) {
    // The clean refusal: a message naming the file and where.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // libhdf5 itself allocates what a mutated file declares (GBs in H5Fopen,
  // before our checks can run): the auto target leaves HDF5 to its own
  // target, fuzzed with FUZZ_HDF5=1 (docs/fuzzing.md).
  static const bool hdf5 = std::getenv("FUZZ_HDF5") != nullptr;
  if (std::string(EDFLOW_FUZZ_FORMAT) == "auto" && !hdf5 && size >= 8 &&
      std::memcmp(data, "\x89HDF\r\n\x1a\n", 8) == 0)
    return 0;
  const std::string& path = edflow::fuzz::write_input(data, size, "");
  read_through(path, io::BadDataPolicy::Stop);
  read_through(path, io::BadDataPolicy::SkipAndCount);
  return 0;
}
