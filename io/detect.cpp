#include "io/detect.h"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace edflow::io {

namespace {

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                    [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); });
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

// Prophesee files all start with "% " header lines; the header says which.
Format prophesee_kind(std::string_view head, const std::string& path) {
  std::string h = lower(head);
  if (h.find("evt 3.0") != std::string::npos || h.find("format evt3") != std::string::npos)
    return Format::Evt3;
  if (h.find("evt 2.0") != std::string::npos || h.find("format evt2") != std::string::npos)
    return Format::Evt2;
  if (h.find("data file containing") != std::string::npos || h.find("% version") != std::string::npos)
    return Format::Dat;
  Format by_name = format_from_name(path);
  if (by_name == Format::Evt2 || by_name == Format::Evt3 || by_name == Format::Dat) return by_name;
  return Format::Unknown;
}

// A text line of numbers: 4 fields is an RPG event, 2 is its size line.
Format text_kind(std::string_view head) {
  auto nl = head.find('\n');
  std::string_view line = head.substr(0, nl);
  if (starts_with(line, "i,t_us,") || starts_with(line, "t_us,") || starts_with(line, "# sensor_size"))
    return Format::Csv;
  int fields = 0;
  bool in_field = false;
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == '\r') {
      in_field = false;
      continue;
    }
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == 'e' || c == '+'))
      return Format::Unknown;
    if (!in_field) ++fields;
    in_field = true;
  }
  return (fields == 4 || fields == 2) ? Format::RpgText : Format::Unknown;
}

}  // namespace

std::string printable(std::string_view bytes) {
  std::string out;
  for (char c : bytes) out += std::isprint(static_cast<unsigned char>(c)) ? c : '.';
  return out;
}

Format detect_from_content(std::string_view head, const std::string& path) {
  if (starts_with(head, "#!AER-DAT4.0")) return Format::Aedat4;
  if (starts_with(head, "#!AER-DAT3")) return Format::Aedat31;
  if (starts_with(head, "#!AER-DAT2.0")) return Format::Aedat2;
  if (starts_with(head, "\x89HDF\r\n\x1a\n")) return Format::Hdf5;
  if (starts_with(head, "% ")) return prophesee_kind(head, path);
  return text_kind(head);
}

Format format_from_name(const std::string& path) {
  std::string p = path;
  if (ends_with(p, ".gz")) p.resize(p.size() - 3);
  if (ends_with(p, ".aedat4")) return Format::Aedat4;
  if (ends_with(p, ".aedat3")) return Format::Aedat31;
  if (ends_with(p, ".aedat") || ends_with(p, ".aedat2") || ends_with(p, ".dat2")) return Format::Aedat2;
  if (ends_with(p, ".txt")) return Format::RpgText;
  if (ends_with(p, ".csv")) return Format::Csv;
  if (ends_with(p, ".evt2") || ends_with(p, ".raw2")) return Format::Evt2;
  if (ends_with(p, ".raw") || ends_with(p, ".evt3")) return Format::Evt3;
  if (ends_with(p, ".dat")) return Format::Dat;
  if (ends_with(p, ".h5") || ends_with(p, ".hdf5")) return Format::Hdf5;
  return Format::Unknown;
}

Format detect_format(const std::string& path) {
  // gzread passes uncompressed files through, so one path serves both.
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw FormatError(path, "", fmt::format("cannot open: {}", std::strerror(errno)));
  std::string head(4096, '\0');
  int got = gzread(f, head.data(), static_cast<unsigned>(head.size()));
  int code = Z_OK;
  std::string why = gzerror(f, &code);
  gzclose(f);
  if (got < 0)
    throw FormatError(path, "offset 0", fmt::format("cannot decompress the file's first bytes: {}", why));
  if (got == 0) throw FormatError(path, "offset 0", "the file is empty");
  head.resize(static_cast<size_t>(got));
  Format f_content = detect_from_content(head, path);
  if (f_content != Format::Unknown) return f_content;
  throw FormatError(path, "offset 0",
                    fmt::format("unrecognised event file format (first bytes: '{}')",
                                printable(std::string_view(head).substr(0, 16))));
}

}  // namespace edflow::io
