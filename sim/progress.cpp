#include "sim/progress.h"

#include <cstdio>
#include <unistd.h>

namespace edflow::sim {

using clock = std::chrono::steady_clock;

Progress::Progress(bool enabled, uint64_t total)
    : enabled_(enabled), total_(total), start_(clock::now()), last_(start_) {}

Progress::~Progress() { finish(); }

bool Progress::stderr_is_terminal() { return isatty(2) == 1; }

void Progress::maybe_print(uint64_t events, Tick simulated) {
  const auto now = clock::now();
  const double since_start = std::chrono::duration<double>(now - start_).count();
  if (since_start < 2.0 || std::chrono::duration<double>(now - last_).count() < 0.5) return;
  last_ = now;
  const double rate = events / since_start;
  if (total_)
    std::fprintf(stderr, "\r[edflow-vp] %llu/%llu events (%.1f %%), %.3f s simulated, %.2f M ev/s   ",
                 static_cast<unsigned long long>(events), static_cast<unsigned long long>(total_),
                 100.0 * events / total_, simulated / 1e12, rate / 1e6);
  else
    std::fprintf(stderr, "\r[edflow-vp] %llu events, %.3f s simulated, %.2f M ev/s   ",
                 static_cast<unsigned long long>(events), simulated / 1e12, rate / 1e6);
  printed_ = true;
}

void Progress::finish() {
  if (printed_) std::fputc('\n', stderr);
  printed_ = false;
  enabled_ = false;
}

}  // namespace edflow::sim
