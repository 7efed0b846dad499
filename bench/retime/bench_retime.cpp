// Re-timing speed (issue 22): events per second of retime_back_end (the
// back end alone) and of retime_chain (the EDFLOW IP's chain and the back
// end) over a work trace, per configuration, on one core, and the trace's
// bytes per event. The trace is EDFLOW_WORK_TRACE's, else demo01's, recorded first
// with the built edflow-vp:
//   build/edflow-vp run -i DATA/davis346-emlb-demo01.aedat4 --record-work /tmp/demo01.work
//   EDFLOW_WORK_TRACE=/tmp/demo01.work build/bench/bench_retime
// Loading the trace is done once and not timed (as fifo-size does). Each configuration decodes the trace again (BM_DecodeOnly: ~1.5 %
// of a chain re-timing, so not kept decoded).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "platforms/davis346zynq/camera_config.h"
#include "platforms/davis346zynq/work_recording.h"
#include "retime/back_end_retimer.h"
#include "retime/chain_retimer.h"

namespace {

using namespace edflow::retime;

// demo01's trace, recorded now into a temporary file (null if that fails).
std::unique_ptr<WorkTrace> record_demo01() {
  const std::string input = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";
  const auto path = std::filesystem::temp_directory_path() / ("bench_retime_" + std::to_string(::getpid()) + ".work");
  const std::string cmd = std::string(EDFLOW_VP) + " run -q -i " + input + " --record-work " + path.string() +
                          " -r /dev/null";
  if (std::system(cmd.c_str()) != 0) return nullptr;
  auto t = std::make_unique<WorkTrace>(WorkTrace::load(path.string()));
  std::filesystem::remove(path);
  return t;
}

const WorkTrace* trace() {
  static std::unique_ptr<WorkTrace> t = [] {
    const char* p = std::getenv("EDFLOW_WORK_TRACE");
    return p ? std::make_unique<WorkTrace>(WorkTrace::load(p)) : record_demo01();
  }();
  return t.get();
}

void run(benchmark::State& state, const std::vector<std::string>& sets) {
  const WorkTrace* t = trace();
  if (!t) return state.SkipWithError("no trace: recording demo01 failed (set EDFLOW_WORK_TRACE to one)");
  const BackEndParams p = back_end_params(*t, sets);
  uint64_t events = 0;
  for (auto _ : state) {
    const Retimed r = retime_back_end(*t, p);
    benchmark::DoNotOptimize(r.events);
    events += r.events;
  }
  state.counters["events_per_s"] = benchmark::Counter(static_cast<double>(events), benchmark::Counter::kIsRate);
  state.counters["trace_bytes_per_event"] =
      static_cast<double>(t->record_bytes()) / static_cast<double>(std::max<uint64_t>(1, t->events()));
}

// The chain: ChainParams of the as-built configuration with `change`
// applied.
template <class Change>
void run_chain(benchmark::State& state, const std::vector<std::string>& back_sets, Change change) {
  const WorkTrace* t = trace();
  if (!t) return state.SkipWithError("no trace: recording demo01 failed (set EDFLOW_WORK_TRACE to one)");
  const ChainParams as_built = edflow::davis::chain_params(edflow::davis::PlatformConfig{});
  ChainParams p = as_built;
  change(p);
  const BackEndParams back = back_end_params(*t, back_sets);
  uint64_t events = 0;
  for (auto _ : state) {
    const Retimed r = retime_chain(*t, p, back);
    if (r.changed) return state.SkipWithError("the configuration is flagged: pick one the chain re-times");
    benchmark::DoNotOptimize(r.events);
    events += r.events;
  }
  state.counters["events_per_s"] = benchmark::Counter(static_cast<double>(events), benchmark::Counter::kIsRate);
  state.counters["trace_bytes_per_event"] =
      static_cast<double>(t->record_bytes()) / static_cast<double>(std::max<uint64_t>(1, t->events()));
}

void BM_ChainAsBuilt(benchmark::State& s) {
  run_chain(s, {}, [](ChainParams&) {});
}
void BM_ChainSmallFifos(benchmark::State& s) {
  run_chain(s, {"edflow.fifo.output=1"}, [](ChainParams& p) {
    p.fifo.sfast_stream = 1, p.fifo.abmof_event = 1, p.fifo.abmof_column = 1, p.fifo.abmof_input = 1;
  });
}
void BM_ChainSlowerPes(benchmark::State& s) {
  run_chain(s, {}, [](ChainParams& p) {
    p.sfast.npc = 2, p.abmof.stream_lead = 6, p.npc = {2, 1, 1};
  });
}

void BM_RetimeAsBuilt(benchmark::State& s) { run(s, {}); }
void BM_RetimeSmallUsb(benchmark::State& s) { run(s, {"usb.fifo_depth=40", "usb.throttle_level=24"}); }
void BM_RetimeSlowLink(benchmark::State& s) {
  run(s, {"usb.bandwidth_mbyte_s=8", "usb.max_packet_bytes=512", "edflow.fifo.output=64"});
}
void BM_DecodeOnly(benchmark::State& state) {
  const WorkTrace* t = trace();
  if (!t) return state.SkipWithError("no trace: recording demo01 failed (set EDFLOW_WORK_TRACE to one)");
  uint64_t events = 0;
  for (auto _ : state) {
    uint64_t sum = 0;
    t->for_each([&](const WorkItem& it) { sum += it.written; });
    benchmark::DoNotOptimize(sum);
    events += t->events();
  }
  state.counters["events_per_s"] = benchmark::Counter(static_cast<double>(events), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_RetimeAsBuilt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RetimeSmallUsb)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RetimeSlowLink)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecodeOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ChainAsBuilt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ChainSmallFifos)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ChainSlowerPes)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
