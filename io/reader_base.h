// What every reader shares: its StreamInfo, its ReaderCounts, and the check
// of each event against the sensor size and the previous timestamp, which
// applies the BadDataPolicy in one place for all formats.
#pragma once
#include <cstdint>
#include <exception>
#include <string>

#include "io/event_stream.h"

namespace edflow::io {

// Where an event was found, turned into text only when something is wrong.
struct Where {
  enum Kind : uint8_t { Offset, Line, PacketEvent, Index } kind;
  uint64_t value;      // byte offset, line number, packet offset or row index
  uint64_t index = 0;  // PacketEvent: the event's index inside the packet
  std::string str() const;
};

class ReaderBase : public EventReader {
 public:
  ReaderBase(Format format, const std::string& path, const ReaderOptions& opts);
  const StreamInfo& info() const override { return info_; }
  const ReaderCounts& counts() const override { return counts_; }
  // Runs fill(); when it throws FormatError partway, returns the events it
  // decoded and rethrows the error on the next call (and every one after).
  size_t read(std::span<Event> out) final;

 protected:
  // Decodes up to out.size() events into out[n...], advancing n as it goes,
  // so that an exception leaves n counting the events already decoded.
  // Leaving n as it was means the end of the stream.
  virtual void fill(std::span<Event> out, size_t& n) = 0;

  // Sets the sensor size from the file unless the options override it.
  void set_size_from_file(uint32_t width, uint32_t height);

  // True to hand e out; false to drop it (counted). Throws FormatError under
  // BadDataPolicy::Stop. Inline: it runs once per event in every reader.
  bool accept(const Event& e, Where w) {
    if (check_range_ && (e.x >= info_.width || e.y >= info_.height)) return reject_range(e, w);
    if (e.t_us < last_t_) return reject_time(e, w);
    last_t_ = e.t_us;
    return true;
  }
  // For coordinates that cannot become an Event (negative, > 65535, or a
  // raw address outside the sensor before a flip); note names the kind.
  bool reject_coordinates(int64_t x, int64_t y, int64_t t, Where w, const char* note = "");
  [[noreturn]] void fail(Where w, const std::string& what) const;

  StreamInfo info_;
  ReaderCounts counts_;
  ReaderOptions opts_;

 private:
  bool reject_range(const Event& e, Where w);
  bool reject_time(const Event& e, Where w);
  void note_skip(Where w, const std::string& why);

  std::exception_ptr pending_;  // the error that ended the stream, once delivered events are out
  bool check_range_ = false;
  int64_t last_t_ = INT64_MIN;
};

}  // namespace edflow::io
