// The work trace's reader (retime/work_trace.h) under libFuzzer. An input
// starting with 'e' is a whole file as `retime --trace` reads it; any
// other is one block's records (after a 4-byte record count) that this
// target frames as a trace, checksum and footer included, so that the
// mutations reach the record decoder rather than die at the checksum.
// The reader's promises: load() ends or throws std::runtime_error naming
// the file; a loaded trace decodes to the events its footer counts, each
// with 1-7 words, its column word among them, a handshake of 0-2, and the
// lost events before it numbered up to its index.
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "fuzz/fuzz_input.h"
#include "retime/work_trace.h"

namespace {

using edflow::fuzz::broken;
namespace rt = edflow::retime;

void le32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>(v >> (8 * i)));
}

// The records framed as a one-block trace of `records` events.
std::string framed(const uint8_t* data, size_t size) {
  uint32_t records = 0;
  if (size >= 4) std::memcpy(&records, data, 4), data += 4, size -= 4;
  const std::string footer = "{\"events\":" + std::to_string(records) + ",\"record_bytes\":" +
                             std::to_string(12 + size) + ",\"lost_after\":[]}";
  std::string f = std::string(rt::kTraceMagic) + "\n{\"time_quantum_ps\":10000}\n";
  le32(f, static_cast<uint32_t>(size));
  le32(f, records);
  le32(f, static_cast<uint32_t>(::crc32(::crc32(0L, Z_NULL, 0), data, static_cast<uInt>(size))));
  f.append(reinterpret_cast<const char*>(data), size);
  f += footer;
  for (int i = 0; i < 8; ++i) f.push_back(static_cast<char>(static_cast<uint64_t>(footer.size()) >> (8 * i)));
  return f;
}

void check(const rt::WorkTrace& t) {
  uint64_t n = 0, next = 0;
  t.for_each([&](const rt::WorkItem& it) {
    const std::string at = "event " + std::to_string(n);
    if (it.words == 0 || it.words > 7 || it.column >= it.words)
      broken(at + " has " + std::to_string(it.words) + " words, column word " + std::to_string(it.column));
    if (it.handshake > 2) broken(at + " has handshake " + std::to_string(it.handshake));
    if (it.index < next || it.lost_n != it.index - next) broken(at + ": its lost events do not fill its gap");
    for (uint32_t k = 0; k < it.lost_n; ++k)
      if (it.lost[k].index != next + k || it.lost[k].handshake > 2) broken(at + ": a lost event out of place");
    next = it.index + 1;
    ++n;
  });
  if (n != t.events()) broken(std::to_string(n) + " events decoded, the footer says " + std::to_string(t.events()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool whole = size > 0 && data[0] == 'e';
  const std::string file = whole ? std::string(reinterpret_cast<const char*>(data), size) : framed(data, size);
  const std::string& path =
      edflow::fuzz::write_input(reinterpret_cast<const uint8_t*>(file.data()), file.size(), ".work");
  try {
    check(rt::WorkTrace::load(path));
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).find(path) == std::string::npos) broken("an error without the file's name: " + std::string(e.what()));
  }
  return 0;
}
