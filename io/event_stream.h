// Streaming event readers and writers: the interface every file format
// implements. Readers hand out events in batches (constant memory for any
// file length); writers take batches.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/event.h"
#include "common/imu_sample.h"

namespace edflow::output {
class OutputFile;
}  // namespace edflow::output

namespace edflow::io {

// Csv: the `[i,]t_us,x,y,p` table the golden files use (optionally .csv.gz).
enum class Format { Aedat2, Aedat31, Aedat4, RpgText, Evt2, Evt3, Dat, Hdf5, Csv, Unknown };

std::string to_string(Format f);
// Parses a format name as the command line spells it ("aedat2", "aedat4",
// "txt", "evt3", ...). Throws std::invalid_argument naming the choices.
Format parse_format(const std::string& name);

// What a reader knows about its stream before or while reading it.
struct StreamInfo {
  Format format = Format::Unknown;
  uint16_t width = 0;   // sensor width in pixels (0 if the file does not say)
  uint16_t height = 0;  // sensor height in pixels
  std::string source;   // path, for messages
  std::string chip;     // e.g. "DAVIS346" when the header names it
  // The DVS events the file says it holds, where it says (HDF5: the dataset
  // length; AEDAT 4.0: the file table), so a caller can tell a short read.
  std::optional<uint64_t> declared_events;
};

// A problem with the input, with where it was found: a byte offset for
// binary formats, a line number for text formats.
class FormatError : public std::runtime_error {
 public:
  FormatError(const std::string& file, std::string where, const std::string& what);
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }

 private:
  std::string file_;
  std::string where_;
};

// A writer's output file (common/output_file.h), its opening errors (no
// folder, no permission, an input's name) thrown as FormatError naming it.
output::OutputFile open_output(const std::string& path);

// How a reader treats data that is readable but wrong (coordinates outside
// the sensor, timestamps going backwards). The default stops with an error:
// data is never silently changed.
enum class BadDataPolicy { Stop, SkipAndCount };

struct ReaderOptions {
  BadDataPolicy policy = BadDataPolicy::Stop;
  std::optional<uint16_t> width;  // override the sensor size from the file
  std::optional<uint16_t> height;
  std::optional<Format> format;  // override content-based detection
  // AEDAT 2.0: the jAER chip class (or a short name like "DAVIS346") to use
  // instead of the file's `# AEChip:` line; it decides the address layout.
  std::optional<std::string> chip;
  // AEDAT 2.0 (DAVIS) and 4.0: keep the IMU samples for take_imu() (else
  // they are only counted). AEDAT 2.0 scales its raw words by imu_full_scale.
  bool collect_imu = false;
  ImuFullScale imu_full_scale;
};

// Counts of what a reader passed over, by reason.
struct ReaderCounts {
  uint64_t events = 0;           // events handed out
  uint64_t skipped_non_dvs = 0;  // APS, IMU, special, trigger, frame data
  uint64_t skipped_out_of_range = 0;
  uint64_t skipped_time_backwards = 0;
  uint64_t skipped_invalid = 0;  // events the file itself marks invalid (AEDAT 3.1), or without a time base
  // AEDAT 4.0: packets (and their elements) on a stream the header does not describe.
  uint64_t unknown_stream_packets = 0;
  uint64_t unknown_stream_elements = 0;
  // The non-DVS elements by kind (each also counted in skipped_non_dvs).
  uint64_t frames = 0;
  uint64_t imu_samples = 0;
  uint64_t triggers = 0;
  // Under SkipAndCount: where and why the first bad event was dropped.
  std::string first_skipped;
  // What the reader found wrong in the file but could read around (e.g. an
  // AEDAT 4.0 file table at a wrong offset), one line each, for reports.
  std::vector<std::string> notes;
};

class EventReader {
 public:
  virtual ~EventReader() = default;
  // Fills out with up to out.size() events, returns how many; 0 means the
  // end of the stream. Throws FormatError on input it cannot read; the
  // events decoded before the problem are handed out first, and the error
  // comes on the next call.
  virtual size_t read(std::span<Event> out) = 0;
  virtual const StreamInfo& info() const = 0;
  virtual const ReaderCounts& counts() const = 0;
  // The IMU samples read so far (ReaderOptions::collect_imu), appended to
  // out and forgotten here; returns how many. The IMU is a second stream
  // beside the events: a sample is handed out once the reader has passed
  // it, so take them after each read(). 0 for formats without IMU data.
  virtual size_t take_imu(std::vector<ImuSample>& out) {
    (void)out;
    return 0;
  }
};

class EventWriter {
 public:
  virtual ~EventWriter() = default;
  virtual void write(std::span<const Event> events) = 0;
  // Flushes and puts the finished file in place (outputs are atomic:
  // common/output_file.h). A writer destroyed without close(), e.g. after an
  // error, leaves no file and any previous file of that name untouched.
  virtual void close() = 0;
};

// Opens a reader, detecting the format from the file's content (the file
// name only breaks ties). Throws FormatError for a missing, empty or
// unrecognised file.
std::unique_ptr<EventReader> open_reader(const std::string& path, const ReaderOptions& opts = {});

// Why the events a reader handed out, all of the stream read, are not
// what the file holds: none at all, or fewer than it declares; "" if they
// are. Commands stop on it unless the user allows a short input.
std::string short_input(const EventReader& reader);

// Opens a writer for format (Format::Unknown: from the file name's ending).
std::unique_ptr<EventWriter> open_writer(const std::string& path, const StreamInfo& info,
                                         Format format = Format::Unknown);

}  // namespace edflow::io
