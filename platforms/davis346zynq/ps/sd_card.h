// The DAVIS346Zynq's microSD card as the playback firmware reads it: a
// list of event files (file number 0, 1, ... in the order given), each
// any format io::open_reader opens, through the run's replay filter so
// the card holds the recording the camera would have seen live. Reads are
// sequential per file (a read elsewhere reopens the file and skips).
//
// Read time (thesis and sources give none; both parameters "assumption"):
// per packet ps.sd_packet_us (the as-built firmware opens, seeks, reads and
// closes the file for every packet through FatFs) plus 8 bytes per event at
// ps.sd_mbyte_s.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/event.h"
#include "io/event_stream.h"
#include "io/replay_filter.h"
#include "platforms/davis346zynq/ps/ps_config.h"
#include "sim/stats.h"
#include "sim/time.h"

namespace edflow::davis {

class SdCard {
 public:
  SdCard(std::vector<std::string> files, io::ReaderOptions reader, io::ReplayOptions replay,
         const PsConfig& cfg);

  size_t files() const { return paths_.size(); }
  // Up to n event words of file `file` from event `first` on (see
  // hal.h sd_read); -1 if there is no such file, -2 if it cannot be read
  // on (error()). *cost: the read time.
  int32_t read(uint32_t file, uint64_t first, uint64_t* words, uint32_t n, sim::Tick* cost);
  const sim::StatGroup& stats() const { return stats_; }
  uint64_t packets() const { return packets_.value(); }
  uint64_t events() const { return events_.value(); }
  sim::Tick busy() const { return busy_.value(); }
  // A file that cannot be read on (corrupt, or an event the generator word
  // cannot hold) ends the playback; the run reports this error.
  const std::string& error() const { return error_; }

 private:
  void open(uint32_t file);
  void fill(uint64_t first, uint64_t* words, uint32_t n, uint32_t* got);

  std::vector<std::string> paths_;
  io::ReaderOptions reader_opts_;
  io::ReplayOptions replay_opts_;
  sim::Tick packet_cost_;
  double ps_per_byte_;
  std::unique_ptr<io::EventReader> open_;
  uint32_t open_file_ = 0;
  uint64_t position_ = 0;  // events of the open file read so far
  std::vector<Event> buf_;
  std::string error_;
  sim::StatGroup stats_;
  sim::Counter& packets_;
  sim::Counter& events_;
  sim::Counter& busy_;
};

}  // namespace edflow::davis
