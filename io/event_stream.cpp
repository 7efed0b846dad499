// The format registry: names, content-based detection and the factories.
#include "io/event_stream.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <utility>

#include "common/output_file.h"
#include "io/detect.h"
#include "io/formats.h"

namespace edflow::io {

namespace {
constexpr std::array<std::pair<Format, const char*>, 9> kNames{{
    {Format::Aedat2, "aedat2"},
    {Format::Aedat31, "aedat3"},
    {Format::Aedat4, "aedat4"},
    {Format::RpgText, "txt"},
    {Format::Evt2, "evt2"},
    {Format::Evt3, "evt3"},
    {Format::Dat, "dat"},
    {Format::Hdf5, "hdf5"},
    {Format::Csv, "csv"},
}};
}  // namespace

std::string to_string(Format f) {
  for (auto& [fmt_, name] : kNames)
    if (fmt_ == f) return name;
  return "unknown";
}

Format parse_format(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  if (n == "aedat31" || n == "aedat3.1") n = "aedat3";
  if (n == "rpg" || n == "text") n = "txt";
  if (n == "h5") n = "hdf5";
  for (auto& [f, fname] : kNames)
    if (n == fname) return f;
  std::string choices;
  for (auto& [f, fname] : kNames) choices += fmt::format("{}{}", choices.empty() ? "" : ", ", fname);
  throw std::invalid_argument(fmt::format("unknown event format '{}' (choices: {})", name, choices));
}

FormatError::FormatError(const std::string& file, std::string where, const std::string& what)
    : std::runtime_error(where.empty() ? fmt::format("{}: {}", file, what)
                                       : fmt::format("{}: {}: {}", file, where, what)),
      file_(file),
      where_(std::move(where)) {}

output::OutputFile open_output(const std::string& path) {
  try {
    return output::OutputFile(path);
  } catch (const output::OutputError& e) {
    throw FormatError(path, "", e.reason());
  }
}

std::unique_ptr<EventReader> open_reader(const std::string& path, const ReaderOptions& opts) {
  Format f = opts.format ? *opts.format : detect_format(path);
  switch (f) {
    case Format::Aedat2:
      return make_aedat2_reader(path, opts);
    case Format::Aedat31:
      return make_aedat31_reader(path, opts);
    case Format::Aedat4:
      return make_aedat4_reader(path, opts);
    case Format::RpgText:
      return make_rpg_text_reader(path, opts);
    case Format::Evt2:
      return make_evt2_reader(path, opts);
    case Format::Evt3:
      return make_evt3_reader(path, opts);
    case Format::Dat:
      return make_dat_reader(path, opts);
    case Format::Hdf5:
      return make_hdf5_reader(path, opts);
    case Format::Csv:
      return make_csv_reader(path, opts);
    default:
      break;
  }
  throw FormatError(path, "", fmt::format("no reader for format '{}'", to_string(f)));
}

std::unique_ptr<EventWriter> open_writer(const std::string& path, const StreamInfo& info, Format format) {
  Format f = format == Format::Unknown ? format_from_name(path) : format;
  switch (f) {
    case Format::Aedat2:
      return make_aedat2_writer(path, info);
    case Format::Aedat4:
      return make_aedat4_writer(path, info);
    case Format::RpgText:
      return make_rpg_text_writer(path, info);
    case Format::Csv:
      return make_csv_writer(path, info);
    case Format::Evt2:
      return make_evt2_writer(path, info);
    case Format::Evt3:
      return make_evt3_writer(path, info);
    case Format::Dat:
      return make_dat_writer(path, info);
    default:
      break;
  }
  throw FormatError(
      path, "",
      fmt::format("no writer for format '{}' (writers: aedat2, aedat4, txt, csv, evt2, evt3, dat)",
                  to_string(f)));
}

}  // namespace edflow::io
