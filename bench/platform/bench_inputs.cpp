#include "bench/platform/bench_inputs.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "io/event_stream.h"

namespace edflow::bench {

namespace fs = std::filesystem;

namespace {

// Reuses a file written before if it exists: the files are deterministic.
bool exists_nonempty(const std::string& p) { return fs::exists(p) && fs::file_size(p) > 0; }

struct Square {
  double x, y;    // top-left corner, pixels
  double vx, vy;  // pixels per second
};

class Rng {  // splitmix64: fast, deterministic across platforms
 public:
  explicit Rng(uint64_t s) : s_(s) {}
  uint64_t next() {
    uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  uint64_t s_;
};

}  // namespace

std::string repeated_recording(const std::string& source, const std::string& dir, uint64_t events) {
  const std::string out = fmt::format("{}/{}_x{}.raw", dir, fs::path(source).stem().string(), events);
  if (exists_nonempty(out)) return out;
  std::vector<Event> all, batch(1 << 16);
  auto r = io::open_reader(source);
  while (size_t n = r->read(batch)) all.insert(all.end(), batch.begin(), batch.begin() + n);
  if (all.empty()) throw std::runtime_error("no events in " + source);
  io::StreamInfo info = r->info();
  auto w = io::open_writer(out + ".tmp", info, io::Format::Evt3);
  const int64_t t0 = all.front().t_us, span = all.back().t_us - t0 + 1000;
  uint64_t written = 0;
  for (int64_t copy = 0; written < events; ++copy) {
    for (Event e : all) {
      e.t_us = e.t_us - t0 + copy * span;
      batch[written % batch.size()] = e;
      if (++written % batch.size() == 0) w->write(batch);
    }
  }
  w->write(std::span<const Event>(batch.data(), written % batch.size()));
  w->close();
  fs::rename(out + ".tmp", out);
  return out;
}

std::string synthetic_stream(const SyntheticSpec& s, const std::string& dir) {
  const uint16_t sw = s.sensor_width ? s.sensor_width : s.width;
  const uint16_t sh = s.sensor_height ? s.sensor_height : s.height;
  if (sw < s.width || sh < s.height) throw std::invalid_argument("synthetic sensor smaller than its scene");
  const std::string out = fmt::format("{}/synth_{}x{}{}_{:g}Meps_{}.raw", dir, s.width, s.height,
                                      sw == s.width && sh == s.height ? "" : fmt::format("_in_{}x{}", sw, sh),
                                      s.rate_eps / 1e6, s.events);
  const int ox = (sw - s.width) / 2, oy = (sh - s.height) / 2;
  if (exists_nonempty(out)) return out;
  Rng rng(s.seed);
  const double side = 0.06 * s.height, sx = s.width / 346.0, sy = s.height / 260.0;
  // Edge pixels per unit speed: a square moving at (vx, vy) sweeps
  // side * (|vx| + |vy|) pixels per second on each of its leading and
  // trailing edges; the speed is chosen so all squares give rate_eps.
  constexpr int kSquares = 12;
  std::vector<Square> sq(kSquares);
  double sweep = 0;
  for (int i = 0; i < kSquares; ++i) {
    const double a = 2 * M_PI * (i + 0.37) / kSquares;
    sq[i] = {rng.uniform() * s.width, rng.uniform() * s.height, std::cos(a) * sx, std::sin(a) * sy};
    sweep += 2 * side * (std::abs(sq[i].vx) + std::abs(sq[i].vy));
  }
  const double speed = s.rate_eps / sweep;  // scale of the unit velocities, px/s
  io::StreamInfo info;
  info.width = sw;
  info.height = sh;
  auto w = io::open_writer(out + ".tmp", info, io::Format::Evt3);
  std::vector<Event> batch;
  batch.reserve(1 << 16);
  for (uint64_t i = 0; i < s.events; ++i) {
    const double t = static_cast<double>(i) / s.rate_eps;  // seconds
    const Square& q = sq[rng.next() % kSquares];
    const double vx = q.vx * speed, vy = q.vy * speed;
    const bool vertical_edge = rng.uniform() * (std::abs(vx) + std::abs(vy)) < std::abs(vx);
    const bool leading = rng.next() & 1;
    const double along = rng.uniform() * side;
    double x = q.x + vx * t, y = q.y + vy * t;
    if (vertical_edge) {
      x += (leading == (vx > 0)) ? side : 0;
      y += along;
    } else {
      y += (leading == (vy > 0)) ? side : 0;
      x += along;
    }
    const auto wrap = [](double v, int n) { return static_cast<uint16_t>(((static_cast<int64_t>(std::floor(v)) % n) + n) % n); };
    batch.push_back({static_cast<int64_t>(t * 1e6), static_cast<uint16_t>(wrap(x, s.width) + ox),
                     static_cast<uint16_t>(wrap(y, s.height) + oy), static_cast<uint8_t>(leading)});
    if (batch.size() == batch.capacity()) {
      w->write(batch);
      batch.clear();
    }
  }
  w->write(batch);
  w->close();
  fs::rename(out + ".tmp", out);
  return out;
}

}  // namespace edflow::bench
