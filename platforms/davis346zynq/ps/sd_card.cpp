#include "platforms/davis346zynq/ps/sd_card.h"

#include <cmath>

#include "platforms/davis346zynq/pl/generator_word.h"

namespace edflow::davis {

SdCard::SdCard(std::vector<std::string> files, io::ReaderOptions reader, io::ReplayOptions replay,
               const PsConfig& cfg)
    : paths_(std::move(files)),
      reader_opts_(reader),
      replay_opts_(replay),
      packet_cost_(static_cast<sim::Tick>(std::llround(cfg.sd_packet_us * sim::kPsPerUs))),
      ps_per_byte_(1e6 / cfg.sd_mbyte_s),
      stats_("ps.sd_card"),
      packets_(stats_.counter("packets", "reads", "packet reads by the playback firmware")),
      events_(stats_.counter("events", "events", "events read from the card")),
      busy_(stats_.counter("busy_time", "ps", "time the PS spent reading the card")) {
  stats_.declare_power(sim::unpriced_power("the SD card is read by the PS, outside the PL's activity"));
  // A missing or unreadable file is the user's error, said before the run.
  for (auto& p : paths_) io::open_reader(p, reader_opts_);
}

void SdCard::open(uint32_t file) {
  open_ = std::make_unique<io::ReplayFilter>(io::open_reader(paths_[file], reader_opts_), replay_opts_);
  open_file_ = file;
  position_ = 0;
}

int32_t SdCard::read(uint32_t file, uint64_t first, uint64_t* words, uint32_t n, sim::Tick* cost) {
  *cost = 0;
  if (file >= paths_.size()) return -1;
  uint32_t got = 0;
  try {
    if (!open_ || open_file_ != file || position_ > first) open(file);
    fill(first, words, n, &got);
  } catch (const std::exception& e) {
    if (error_.empty()) error_ = e.what();  // the readers' messages name the file and place
    open_.reset();
    return -2;
  }
  ++packets_;
  events_ += got;
  *cost = packet_cost_ + static_cast<sim::Tick>(std::llround(8.0 * got * ps_per_byte_));
  busy_ += *cost;
  return static_cast<int32_t>(got);
}

void SdCard::fill(uint64_t first, uint64_t* words, uint32_t n, uint32_t* count) {
  uint32_t& got = *count;
  while (got < n) {
    // Skip to `first`, then take up to n events.
    const uint64_t skip = first > position_ ? first - position_ : 0;
    buf_.resize(static_cast<size_t>(std::min<uint64_t>(skip ? skip : n - got, 4096)));
    const size_t k = open_->read(buf_);
    if (k == 0) break;
    if (skip) {
      position_ += k;
      continue;
    }
    for (size_t i = 0; i < k; ++i) words[got + i] = encode_generator_word(buf_[i], position_ + i);
    position_ += k;
    got += static_cast<uint32_t>(k);
  }
}

}  // namespace edflow::davis
