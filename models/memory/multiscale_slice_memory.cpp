#include "models/memory/multiscale_slice_memory.h"

#include <algorithm>
#include <string>

namespace edflow::memory {

namespace {

SliceRam make_ram(const SliceMemoryConfig& cfg, int scale, bool sfast) {
  const int w = sfast && cfg.sfast_sensor_width ? cfg.sfast_sensor_width : cfg.sensor_width;
  const int h = sfast && cfg.sfast_sensor_height ? cfg.sfast_sensor_height : cfg.sensor_height;
  const int64_t x = next_pow2(w) >> scale;
  const int64_t y_words = std::max<int64_t>(1, (next_pow2(h) / cfg.pixels_per_word) >> scale);
  ArraySpec a;
  a.name = std::string(sfast ? "sfast" : "abmof") + ".scale" + std::to_string(scale);
  a.dims = {cfg.slices, std::max<int64_t>(1, x), y_words};
  a.element_bits = cfg.bits_per_pixel * cfg.pixels_per_word;
  a.ports = cfg.ports;
  a.partitions = {{1, Split::Complete, 0}};  // ARRAY_PARTITION complete dim=1
  return SliceRam{a.name, scale, sfast, BankedArray(a)};
}

}  // namespace

MultiscaleSliceMemory::MultiscaleSliceMemory(const SliceMemoryConfig& cfg) : cfg_(cfg) {
  for (int s = 0; s < cfg_.scales; ++s) rams_.push_back(make_ram(cfg_, s, false));
  // SFAST checks corners on the coarse scale only (§6.4.2), x >> 2 as built.
  if (cfg_.sfast_copy) rams_.push_back(make_ram(cfg_, 2, true));
}

int64_t MultiscaleSliceMemory::ram_blocks() const {
  int64_t n = 0;
  for (auto& r : rams_) n += r.array.banks();
  return n;
}

int64_t MultiscaleSliceMemory::abmof_bram18k() const {
  int64_t n = 0;
  for (auto& r : rams_)
    if (!r.sfast) n += r.bram18k();
  return n;
}

int64_t MultiscaleSliceMemory::sfast_bram18k() const {
  const auto* r = sfast_ram();
  return r ? r->bram18k() : 0;
}

const SliceRam* MultiscaleSliceMemory::sfast_ram() const {
  for (auto& r : rams_)
    if (r.sfast) return &r;
  return nullptr;
}

double MultiscaleSliceMemory::needed_bits() const {
  double scale_sum = 0;
  for (int s = 0; s < cfg_.scales; ++s) scale_sum += 1.0 / static_cast<double>(1 << (2 * s));
  return static_cast<double>(cfg_.sensor_width) * cfg_.sensor_height * scale_sum * cfg_.slices *
         cfg_.bits_per_pixel;
}

int64_t MultiscaleSliceMemory::clear_cycles() const {
  // Writes per cycle into one slice: its bank's write ports (SimpleDual has
  // one write port; TrueDual two). Scales clear in parallel (separate RAMs).
  const int64_t w = cfg_.ports == PortMode::TrueDual ? 2 : 1;
  int64_t worst = 0;
  for (auto& r : rams_) worst = std::max(worst, (r.words_per_slice() + w - 1) / w);
  return worst;
}

}  // namespace edflow::memory
