#include "synth/dvs_emulator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace edflow::synth {
namespace {

struct Pending {
  double t_s;
  uint32_t pixel;
  SynthEvent e;
};

// The per-pixel state of the array and the random sources, so the frame
// loop in emulate() stays short.
class PixelArray {
 public:
  PixelArray(const Scene& scene, const DvsParams& p)
      : scene_(scene), p_(p), w_(scene.size().width), h_(scene.size().height),
        n_(static_cast<size_t>(w_) * h_), rng_(p.seed) {
    if (p.contrast_on <= 0 || p.contrast_off <= 0) throw std::invalid_argument("contrast thresholds must be > 0");
    if (p.refractory_us < 0) throw std::invalid_argument("refractory_us must be >= 0");
    last_us_.assign(n_, std::numeric_limits<int64_t>::min() / 2);
    con_.assign(n_, p.contrast_on);
    coff_.assign(n_, p.contrast_off);
    std::normal_distribution<double> spread(0.0, 1.0);
    if (p.threshold_sigma > 0)
      for (size_t i = 0; i < n_; ++i) {
        con_[i] = std::max(0.01, p.contrast_on * (1 + p.threshold_sigma * spread(rng_)));
        coff_[i] = std::max(0.01, p.contrast_off * (1 + p.threshold_sigma * spread(rng_)));
      }
    std::uniform_int_distribution<uint32_t> pick(0, static_cast<uint32_t>(n_ - 1));
    std::uniform_real_distribution<double> phase(0.0, 1.0);
    for (int i = 0; i < p.hot_pixels; ++i) hot_.push_back({pick(rng_), phase(rng_)});
  }

  void start(const cv::Mat& lin) {
    lin.convertTo(lin_prev_, CV_32F);
    to_log(lin_prev_, prev_);
    ref_ = prev_.clone();
    cur_ = prev_.clone();
  }

  // All events in (t0, t1], appended to out (unsorted).
  void step(double t0, double t1, const cv::Mat& lin, std::vector<Pending>& out, EmulatorStats& st) {
    // Rows whose intensity did not change cost a compare: a dot or a few
    // shapes touch a small part of the array, and the log is the expensive part.
    std::vector<uint8_t> changed(static_cast<size_t>(h_), 0);
    for (int y = 0; y < h_; ++y) {
      if (std::memcmp(lin.ptr<float>(y), lin_prev_.ptr<float>(y), sizeof(float) * size_t(w_)) == 0) {
        std::memcpy(cur_.ptr<float>(y), prev_.ptr<float>(y), sizeof(float) * size_t(w_));
        continue;
      }
      changed[size_t(y)] = 1;
      cv::Mat row = cur_.row(y);
      cv::add(lin.row(y), p_.log_eps, row);
      cv::log(row, row);
      std::memcpy(lin_prev_.ptr<float>(y), lin.ptr<float>(y), sizeof(float) * size_t(w_));
    }
    const double dt = t1 - t0;
    for (int y = 0; y < h_; ++y) {
      if (!changed[size_t(y)]) continue;
      const float* l0 = prev_.ptr<float>(y);
      const float* l1 = cur_.ptr<float>(y);
      float* ref = ref_.ptr<float>(y);
      for (int x = 0; x < w_; ++x) {
        if (l1[x] == l0[x]) continue;
        const uint32_t i = static_cast<uint32_t>(y * w_ + x);
        const double a = l0[x], b = l1[x];
        const bool up = b > a;
        const double c = up ? con_[i] : coff_[i];
        double level = ref[x];
        // Every threshold crossing on the straight line from a to b.
        while (up ? level + c <= b : level - c >= b) {
          level += up ? c : -c;
          const double t = t0 + (level - a) / (b - a) * dt;
          if (emit(i, x, y, t, up ? 1 : 0, EventKind::Signal, out)) ++st.signal_events;
          else ++st.refractory_suppressed;
        }
        ref[x] = static_cast<float>(level);
      }
    }
    std::swap(prev_, cur_);
    add_noise(t0, t1, out, st);
  }

 private:
  void to_log(const cv::Mat& lin, cv::Mat& out) const {
    lin.convertTo(out, CV_32F);
    out += p_.log_eps;
    cv::log(out, out);
  }

  // A pixel held in reset after an event (refractory period) loses the
  // crossing: the reference still moves, as the reset pixel follows its input.
  bool emit(uint32_t i, int x, int y, double t, uint8_t pol, EventKind kind, std::vector<Pending>& out) {
    const int64_t t_us = static_cast<int64_t>(std::llround(t * 1e6));
    if (t_us - last_us_[i] < p_.refractory_us) return false;
    last_us_[i] = t_us;
    const Velocity v = scene_.flow(x, y, t);
    SynthEvent e{Event{t_us, static_cast<uint16_t>(x), static_cast<uint16_t>(y), pol},
                 static_cast<float>(v.vx), static_cast<float>(v.vy), kind};
    out.push_back({t, i, e});
    return true;
  }

  void add_noise(double t0, double t1, std::vector<Pending>& out, EmulatorStats& st) {
    const double dt = t1 - t0;
    std::uniform_real_distribution<double> when(t0, t1);
    if (p_.noise_rate_hz > 0) {
      std::poisson_distribution<int64_t> count(p_.noise_rate_hz * static_cast<double>(n_) * dt);
      std::uniform_int_distribution<uint32_t> pick(0, static_cast<uint32_t>(n_ - 1));
      std::bernoulli_distribution on(0.5);
      for (int64_t k = count(rng_); k > 0; --k) {
        const uint32_t i = pick(rng_);
        const double t = when(rng_);
        if (emit(i, static_cast<int>(i % w_), static_cast<int>(i / w_), t, on(rng_), EventKind::Noise, out))
          ++st.noise_events;
      }
    }
    // Hot pixels fire periodically with a random phase each; always ON.
    if (p_.hot_pixel_rate_hz > 0)
      for (const auto& [i, phase] : hot_) {
        const double period = 1.0 / p_.hot_pixel_rate_hz;
        for (double t = (std::floor(t0 / period - phase) + 1 + phase) * period; t <= t1; t += period)
          if (t > t0 && emit(i, static_cast<int>(i % w_), static_cast<int>(i / w_), t, 1,
                             EventKind::HotPixel, out))
            ++st.hot_pixel_events;
      }
  }

  const Scene& scene_;
  const DvsParams& p_;
  int w_, h_;
  size_t n_;
  std::mt19937_64 rng_;
  cv::Mat lin_prev_;          // linear intensity of the last frame
  cv::Mat prev_, cur_, ref_;  // log intensity: last frame, this frame, at the last event
  std::vector<int64_t> last_us_;
  std::vector<double> con_, coff_;
  std::vector<std::pair<uint32_t, double>> hot_;
};

}  // namespace

EmulatorStats emulate(const Scene& scene, const DvsParams& p, const EventSink& sink) {
  if (p.max_px_per_frame <= 0 || p.min_frame_dt_us < 1 || p.max_frame_dt_us < p.min_frame_dt_us)
    throw std::invalid_argument("frame step: need max_px_per_frame > 0 and 1 <= min <= max frame dt");
  PixelArray array(scene, p);
  EmulatorStats st;
  cv::Mat frame;
  scene.render(0.0, frame);
  array.start(frame);
  std::vector<Pending> pending;
  std::vector<SynthEvent> batch;
  const double end = scene.duration_s();
  double t0 = 0;
  while (t0 < end) {
    // Frame step from the fastest motion now, so sub-pixel interpolation holds.
    const double v = scene.max_speed_pps(t0);
    double dt = v > 0 ? p.max_px_per_frame / v : p.max_frame_dt_us * 1e-6;
    dt = std::clamp(dt, p.min_frame_dt_us * 1e-6, p.max_frame_dt_us * 1e-6);
    const double t1 = std::min(end, t0 + dt);
    scene.render(t1, frame);
    pending.clear();
    array.step(t0, t1, frame, pending, st);
    ++st.frames;
    // Time order; ties by pixel index so the order never depends on the sort.
    std::sort(pending.begin(), pending.end(), [](const Pending& a, const Pending& b) {
      return a.e.ev.t_us != b.e.ev.t_us ? a.e.ev.t_us < b.e.ev.t_us
                                        : (a.t_s != b.t_s ? a.t_s < b.t_s : a.pixel < b.pixel);
    });
    batch.clear();
    for (const Pending& e : pending) batch.push_back(e.e);
    if (!batch.empty()) sink(batch);
    t0 = t1;
  }
  return st;
}

}  // namespace edflow::synth
