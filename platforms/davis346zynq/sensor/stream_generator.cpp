#include "platforms/davis346zynq/sensor/stream_generator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace edflow::davis {

static double number(const std::string& key, const std::string& v) {
  size_t used = 0;
  double d = 0;
  try {
    d = std::stod(v, &used);
  } catch (...) {
    used = 0;
  }
  if (used != v.size() || !(d >= 0) || !std::isfinite(d))
    throw std::invalid_argument("--generate: " + key + "=" + v + " is not a non-negative number");
  return d;
}

StreamGenerator::StreamGenerator(const std::string& spec) {
  info_.format = io::Format::Unknown;
  info_.width = 346;
  info_.height = 260;
  info_.source = "generated:" + spec;
  const auto colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  if (name == "random") pattern_ = Pattern::Random;
  else if (name == "rows") pattern_ = Pattern::Rows;
  else if (name == "row") pattern_ = Pattern::Row;
  else throw std::invalid_argument("--generate: unknown pattern '" + name + "' (random, rows, row)");
  std::stringstream rest(colon == std::string::npos ? "" : spec.substr(colon + 1));
  for (std::string kv; std::getline(rest, kv, ',');) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--generate: expected key=value, got '" + kv + "'");
    const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
    const double d = number(k, v);
    if (k == "rate_meps") rate_eps_ = d * 1e6;
    else if (k == "events") events_ = static_cast<uint64_t>(d);
    else if (k == "seed") rng_.seed(static_cast<uint64_t>(d));
    else if (k == "width") info_.width = static_cast<uint16_t>(d);
    else if (k == "height") info_.height = static_cast<uint16_t>(d);
    else throw std::invalid_argument("--generate: unknown key '" + k + "' (rate_meps, events, seed, width, height)");
  }
  if (rate_eps_ <= 0) throw std::invalid_argument("--generate: rate_meps must be above 0");
  if (info_.width < 1 || info_.height < 1) throw std::invalid_argument("--generate: empty sensor");
}

// Event i of the stream (read() makes the Random pattern's with fill_random).
Event StreamGenerator::make(uint64_t i) {
  Event e;
  e.t_us = static_cast<int64_t>(static_cast<double>(i) * 1e6 / rate_eps_);
  const uint64_t w = info_.width, h = info_.height;
  switch (pattern_) {
    case Pattern::Random:
      e.x = static_cast<uint16_t>(rng_() % w);
      e.y = static_cast<uint16_t>(rng_() % h);
      break;
    case Pattern::Rows:
      e.x = static_cast<uint16_t>((i * 7) % w);
      e.y = static_cast<uint16_t>(i % h);
      break;
    case Pattern::Row:
      e.x = static_cast<uint16_t>(i % w);
      e.y = static_cast<uint16_t>((static_cast<uint64_t>(e.t_us) * 13) % h);
      break;
  }
  e.p = static_cast<uint8_t>(i & 1);
  return e;
}

template <uint32_t W, uint32_t H>
void StreamGenerator::fill_random(std::span<Event> out) {
  const uint64_t w = W ? W : info_.width, h = H ? H : info_.height;
  const double rate = rate_eps_;
  uint64_t i = next_;
  for (Event& e : out) {
    e.t_us = static_cast<int64_t>(static_cast<double>(i) * 1e6 / rate);
    e.x = static_cast<uint16_t>(rng_() % w);  // x first: make()'s order of draws
    e.y = static_cast<uint16_t>(rng_() % h);
    e.p = static_cast<uint8_t>(i & 1);
    ++i;
  }
}

size_t StreamGenerator::read(std::span<Event> out) {
  const size_t n = static_cast<size_t>(std::min<uint64_t>(out.size(), events_ - next_));
  if (pattern_ == Pattern::Random) {
    if (info_.width == 346 && info_.height == 260) fill_random<346, 260>(out.first(n));
    else fill_random<0, 0>(out.first(n));
    next_ += n;
  } else {
    for (size_t k = 0; k < n; ++k) out[k] = make(next_++);
  }
  counts_.events += n;
  return n;
}

}  // namespace edflow::davis
