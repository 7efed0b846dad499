#include "io/text_sink.h"

#include <fmt/format.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>

#include "io/event_stream.h"

namespace edflow::io {

TextSink::TextSink(const std::string& path) : out_(open_output(path)) {
  const bool gz = path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
  if (!gz) return;
  // zlib closes its descriptor at gzclose(); out_ keeps its own to sync and
  // rename the file after.
  const int fd = ::dup(out_.fd());
  gzFile f = fd >= 0 ? gzdopen(fd, "wb6") : nullptr;
  if (!f) {
    if (fd >= 0) ::close(fd);
    throw FormatError(path, "", fmt::format("cannot be written: {}", std::strerror(errno)));
  }
  gzbuffer(f, 256 * 1024);
  gz_ = f;
}

TextSink::~TextSink() {
  if (gz_) gzclose(static_cast<gzFile>(gz_));  // out_ then removes the unfinished file
}

void TextSink::write(std::string_view text) {
  if (closed_) throw FormatError(out_.path(), "", "write after close");
  if (text.empty()) return;
  if (!gz_) {
    try {
      out_.write(text);
    } catch (const output::OutputError& e) {
      throw FormatError(out_.path(), "", e.reason());
    }
    return;
  }
  if (gzwrite(static_cast<gzFile>(gz_), text.data(), static_cast<unsigned>(text.size())) == 0) {
    int code = 0;
    const char* why = gzerror(static_cast<gzFile>(gz_), &code);
    throw FormatError(out_.path(), "", fmt::format("error while writing: {}",
                                                   code == Z_ERRNO ? std::strerror(errno) : why));
  }
}

void TextSink::close() {
  if (closed_) return;
  closed_ = true;
  if (gz_) {
    const int rc = gzclose(static_cast<gzFile>(gz_));
    gz_ = nullptr;
    if (rc != Z_OK)
      throw FormatError(out_.path(), "", fmt::format("error while writing: {}",
                                                     rc == Z_ERRNO ? std::strerror(errno) : "zlib error"));
  }
  try {
    out_.commit();
  } catch (const output::OutputError& e) {
    throw FormatError(out_.path(), "", e.reason());
  }
}

}  // namespace edflow::io
