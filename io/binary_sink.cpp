#include "io/binary_sink.h"

#include "io/event_stream.h"

namespace edflow::io {

BinarySink::BinarySink(const std::string& path) : out_(open_output(path)) {}

void BinarySink::write(const void* data, size_t n) {
  try {
    out_.write(data, n);
  } catch (const output::OutputError& e) {
    throw FormatError(path(), "", e.reason());
  }
}

void BinarySink::close() {
  try {
    out_.commit();
  } catch (const output::OutputError& e) {
    throw FormatError(path(), "", e.reason());
  }
}

}  // namespace edflow::io
