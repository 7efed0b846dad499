// Speed of the simulation core: simulated items per wall second through a
// chain of timed PEs and FIFOs, with temporal decoupling off (quantum 0)
// and on. Each iteration elaborates and runs a fresh model in a child
// process (SystemC allows one elaboration per process); the time measured
// is the child's sc_start() alone.
#include <benchmark/benchmark.h>

#include "sim/run.h"
#include "tests/sim/test_pes.h"
#include "tests/support/isolated.h"

using namespace edflow;
using sim::Tick;

namespace {

constexpr Tick kCycle = 10'000;

double run_chain(uint64_t items, int stages, Tick quantum, size_t depth) {
  auto r = test::run_isolated([=] {
    sim::ClockDomain clk(100.0);
    std::vector<Tick> times(items);
    for (uint64_t i = 0; i < items; ++i) times[i] = i * 8 * kCycle;
    std::vector<std::unique_ptr<sim::TimedFifo<uint64_t>>> fifos;
    for (int s = 0; s <= stages; ++s) {
      // Appended, not "f" + to_string: GCC 12 warns falsely (-Wrestrict) on that.
      std::string name = "f";
      name += std::to_string(s);
      fifos.push_back(std::make_unique<sim::TimedFifo<uint64_t>>(name, depth, kCycle, kCycle));
    }
    test::SourcePe src("src", clk, times, *fifos[0]);
    std::vector<std::unique_ptr<test::StagePe>> pes;
    for (int s = 0; s < stages; ++s)
      pes.push_back(std::make_unique<test::StagePe>(
          ("pe" + std::to_string(s)).c_str(), clk, *fifos[s], *fifos[s + 1],
          [](uint64_t x) { return 4 + x % 5; }, [](uint64_t) { return 6; }));
    test::SinkPe sink("sink", clk, *fifos[stages], 1);
    fifos[0]->bind(src.local(), stages ? pes[0]->local() : sink.local());
    for (int s = 0; s < stages; ++s)
      fifos[s + 1]->bind(pes[s]->local(), s + 1 < stages ? pes[s + 1]->local() : sink.local());
    auto out = sim::run_to_completion(quantum);
    return nlohmann::json{{"wall", out.wall_seconds}, {"items", sink.got.size()}};
  });
  if (!r.ok) return -1;
  return r.value["wall"].get<double>();
}

void BM_PipelineChain(benchmark::State& state) {
  const uint64_t items = static_cast<uint64_t>(state.range(0));
  const int stages = static_cast<int>(state.range(1));
  const Tick quantum = state.range(2) ? Tick{1'000'000'000} : 0;  // 1 ms or none
  for (auto _ : state) {
    const double wall = run_chain(items, stages, quantum, 16);
    if (wall < 0) {
      state.SkipWithError("child failed");
      return;
    }
    state.SetIterationTime(wall);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * items));
  state.counters["pe_items_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * items * (stages + 2)), benchmark::Counter::kIsRate);
}

}  // namespace

// args: items, PEs between source and sink, decoupling (0 off, 1 on)
BENCHMARK(BM_PipelineChain)
    ->Args({200000, 4, 0})
    ->Args({200000, 4, 1})
    ->Args({200000, 8, 1})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
