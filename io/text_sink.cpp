#include "io/text_sink.h"

#include <fmt/format.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>

#include "io/event_stream.h"

namespace edflow::io {

TextSink::TextSink(const std::string& path) : path_(path) {
  bool gz = path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
  // "T": transparent (uncompressed) writing through the same interface.
  gzFile f = gzopen(path.c_str(), gz ? "wb6" : "wbT");
  if (!f) throw FormatError(path, "", fmt::format("cannot create: {}", std::strerror(errno)));
  gzbuffer(f, 256 * 1024);
  gz_ = f;
}

TextSink::~TextSink() {
  try {
    close();
  } catch (...) {  // destructors must not throw; call close() to see errors
  }
}

void TextSink::write(std::string_view text) {
  if (!gz_) throw FormatError(path_, "", "write after close");
  if (text.empty()) return;
  if (gzwrite(static_cast<gzFile>(gz_), text.data(), static_cast<unsigned>(text.size())) == 0) {
    int code = 0;
    throw FormatError(path_, "", fmt::format("write error: {}", gzerror(static_cast<gzFile>(gz_), &code)));
  }
}

void TextSink::close() {
  if (!gz_) return;
  int rc = gzclose(static_cast<gzFile>(gz_));
  gz_ = nullptr;
  if (rc != Z_OK) throw FormatError(path_, "", "error while closing (disk full?)");
}

}  // namespace edflow::io
