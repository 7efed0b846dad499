#include "apps/fifo_retimed_probes.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "common/param_tree.h"
#include "platforms/davis346zynq/camera_params.h"
#include "platforms/davis346zynq/platform_config.h"
#include "platforms/davis346zynq/work_recording.h"
#include "retime/back_end_retimer.h"
#include "retime/chain_retimer.h"

namespace edflow::app {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The IP's timing parameters of the as-built runs with `sets` over them
// (the runs take no other parameter).
retime::ChainParams chain_params(const std::vector<std::string>& sets) {
  davis::PlatformConfig cfg;
  ParamTree tree;
  davis::configure(cfg, tree, {"as-built", "", "", sets});
  return davis::chain_params(cfg);
}

}  // namespace

bool RetimedProbes::load(const std::vector<std::filesystem::path>& traces) {
  try {
    for (const auto& t : traces) traces_.push_back(std::make_unique<retime::WorkTrace>(retime::WorkTrace::load(t)));
  } catch (const std::exception& e) {
    turn_off(e.what());
  }
  return off_.empty();
}

void RetimedProbes::turn_off(const std::string& why) {
  traces_.clear();
  off_ = why;
}

Retiming RetimedProbes::retime_one(const std::vector<std::string>& sets) const {
  Retiming out;
  for (const auto& set : sets)
    if (!retime::is_covered(set.substr(0, set.find('=')))) return out;
  retime::ChainParams chain;
  try {
    chain = chain_params(sets);
  } catch (const std::invalid_argument&) {
    return out;  // a configuration the platform refuses (a DVS FIFO within its almost-full margin): its run says why
  }
  out.covered = true;
  for (size_t s = 0; s < traces_.size(); ++s) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = retime::retime_chain(*traces_[s], chain, retime::back_end_params(*traces_[s], sets));
    const double wall = seconds_since(t0);
    if (r.changed) {
      std::string all;
      for (const auto& set : sets) all += (all.empty() ? "" : " ") + set;
      out.fell_back = fmt::format("{}: {}: event {} at {}: {}", labels_[s], all, r.changed->event_index,
                                  r.changed->place, r.changed->reason);
      out.figures.clear();
      return out;
    }
    out.figures.push_back(figures_of(r.report, 0, ""));
    out.figures.back().wall_s = wall;
  }
  return out;
}

// On threads: the traces are only read and each re-timing has its own
// state, so the re-timings are independent.
std::vector<Retiming> RetimedProbes::retime(const std::vector<std::vector<std::string>>& sets, size_t jobs) {
  std::vector<Retiming> out(sets.size());
  if (traces_.empty()) return out;
  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<size_t> next{0};
  const auto work = [&] {
    for (size_t i; (i = next++) < sets.size();) {
      try {
        out[i] = retime_one(sets[i]);
      } catch (...) {
        out[i].error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  for (size_t k = 1; k < std::min(jobs, sets.size()); ++k) threads.emplace_back(work);
  work();
  for (auto& t : threads) t.join();
  wall_s_ += seconds_since(t0);
  return out;
}

}  // namespace edflow::app
