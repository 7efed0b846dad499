#include "sim/stall_injection.h"

#include <cmath>
#include <stdexcept>

#include "sim/pe.h"
#include "sim/trace_window.h"

namespace edflow::sim {

namespace {

// FNV-1a: the PE's own stream from its name, the same on every host.
uint64_t name_hash(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

StallInjector::StallInjector(const StallConfig& c, const std::string& pe, StatGroup& stats)
    : random_(c.mode == StallMode::Random),
      threshold_(static_cast<uint64_t>(std::ldexp(c.probability.get(), 53))),
      every_(static_cast<uint64_t>(c.every.get())),
      burst_(static_cast<uint64_t>(c.burst.get())),
      stall_cycles_(static_cast<uint64_t>(c.cycles.get())),
      rng_(static_cast<uint64_t>(c.seed.get()) ^ name_hash(pe)),
      stalled_(stats.counter("injected_stalls", "items", "items given an injected stall (stall.*)")),
      cycles_(stats.counter("injected_stall_cycles", "cycles", "cycles of injected stall (stall.*)")) {}

uint64_t Pe::injected_next() { return injected_->next(); }

std::vector<std::unique_ptr<StallInjector>> inject_stalls(const StallConfig& c) {
  std::vector<std::unique_ptr<StallInjector>> out;
  if (!c.on()) return out;
  std::string some;
  for (Pe* p : Pe::all()) {
    if (some.size() < 200) some += (some.empty() ? "" : ", ") + std::string(p->name());
    if (!name_matches(c.pes.get(), p->name())) continue;
    out.push_back(std::make_unique<StallInjector>(c, p->name(), p->stall_stats()));
    p->inject_stalls(out.back().get());
  }
  if (out.empty())
    throw std::invalid_argument("parameter stall.pes = '" + c.pes.get() + "' matches no PE (PEs: " + some +
                                ", ...)");
  return out;
}

}  // namespace edflow::sim
