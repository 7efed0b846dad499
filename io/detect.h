// Format detection from a file's first bytes; the name only breaks ties.
#pragma once
#include <string>
#include <string_view>

#include "io/event_stream.h"

namespace edflow::io {

// Throws FormatError for a missing, empty or unrecognised file.
Format detect_format(const std::string& path);
// From the first bytes alone (decompressed when the file is gzip); Unknown
// when they do not decide. Exposed for tests.
Format detect_from_content(std::string_view head, const std::string& path);
// From the file name's ending (".aedat4", ".txt", ".csv.gz", ...).
Format format_from_name(const std::string& path);

// Bytes for a message: non-printable characters shown as '.'.
std::string printable(std::string_view bytes);

}  // namespace edflow::io
