#include "bench/platform/bench_kernels.h"

#include <time.h>

#include <algorithm>
#include <random>
#include <vector>

#include "io/event_stream.h"
#include "reference/block_sums.h"
#include "reference/scale_matcher.h"
#include "reference/sfast_as_built.h"

namespace edflow::bench {

namespace {

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

template <class F>
double best_of(int reps, F&& f) {
  double best = 1e30;
  for (int i = 0; i < reps; ++i) {
    const double t0 = cpu_seconds();
    f();
    best = std::min(best, cpu_seconds() - t0);
  }
  return best;
}

ref::MatchPatch random_patch(int block, double density, std::mt19937& g) {
  ref::MatchPatch p;
  p.block = block;
  std::bernoulli_distribution nz(density);
  std::uniform_int_distribution<int> count(1, 15);
  for (int x = 0; x < block; ++x)
    for (int y = 0; y < block; ++y) p.ref[x][y] = nz(g) ? static_cast<uint8_t>(count(g)) : 0;
  const int area = block + 2 * ref::MatchPatch::kRadius;
  for (int x = 0; x < area; ++x)
    for (int y = 0; y < area; ++y) p.tag[x][y] = nz(g) ? static_cast<uint8_t>(count(g)) : 0;
  return p;
}

}  // namespace

nlohmann::json sad_block_match(double density, int repeats) {
  constexpr int kBlocks[3] = {25, 13, 7}, kMinValid[3] = {6, 1, 0};
  constexpr int kPatches = 64;
  std::mt19937 g(3);
  std::vector<ref::MatchPatch> patches[3];
  std::vector<ref::ScaleMatcher> matchers;
  for (int s = 0; s < 3; ++s) {
    ref::RowSummerConfig c;
    c.block = kBlocks[s];
    c.min_valid = kMinValid[s];
    c.zero_count_in_inner_loop = s < 2;
    matchers.emplace_back(c);
    for (int i = 0; i < kPatches; ++i) patches[s].push_back(random_patch(kBlocks[s], density, g));
  }
  uint64_t sink = 0, sads = 0;
  const int vectors = 4000;
  auto match_all = [&] {
    for (int v = 0; v < vectors; ++v)
      for (int s = 0; s < 3; ++s) {
        ref::ScaleWork w;
        auto m = matchers[s].match(patches[s][v % kPatches], nullptr, &w);
        sink += m.min_sad;
        sads += w.sad_ops;
      }
  };
  const double t = best_of(repeats, match_all);
  const uint64_t sads_per_run = sads / static_cast<uint64_t>(repeats), checksum = sink;
  // The same with each kernel the CPU has, so they compare in one run.
  nlohmann::json by_kernel;
  const ref::BlockSumKernel dflt = ref::block_sum_kernel();
  for (auto k : {ref::BlockSumKernel::Portable, ref::BlockSumKernel::Avx2, ref::BlockSumKernel::Avx512})
    if (ref::set_block_sum_kernel(k)) by_kernel[ref::block_sum_kernel_name(k)] = vectors / best_of(repeats, match_all);
  ref::set_block_sum_kernel(dflt);
  // The same match through the per-column path (col_sad per pair, then
  // RowSummer::add_column: the kernel's definition), so the fused kernel's
  // gain is measured in one run.
  uint64_t sink_simple = 0;
  const double t_simple = best_of(repeats, [&] {
    for (int v = 0; v < vectors; ++v)
      for (int s = 0; s < 3; ++s) sink_simple += matchers[s].match_simple(patches[s][v % kPatches], nullptr, nullptr).min_sad;
  });
  return {{"vectors_per_s", vectors / t},
          {"kernel", ref::block_sum_kernel_name(dflt)},
          {"vectors_per_s_by_kernel", by_kernel},
          {"simple_col_sad_vectors_per_s", vectors / t_simple},
          {"same_result_as_simple", sink_simple == checksum},
          {"sads_per_vector", sads_per_run / vectors},
          {"sads_per_s", static_cast<double>(sads_per_run) / t},
          {"ns_per_vector", 1e9 * t / vectors},
          {"density", density},
          {"checksum", checksum}};
}

nlohmann::json sfast_check(const std::string& recording) {
  std::vector<Event> all, batch(1 << 16);
  auto r = io::open_reader(recording);
  while (size_t n = r->read(batch)) all.insert(all.end(), batch.begin(), batch.begin() + n);
  uint64_t corners = 0;
  const double t = best_of(3, [&] {
    ref::SfastAsBuilt sfast;  // fresh state per repetition: same work each time
    corners = 0;
    for (const Event& e : all) corners += sfast.process(e).corner;
  });
  return {{"events", all.size()}, {"corners", corners}, {"events_per_s", all.size() / t},
          {"ns_per_event", 1e9 * t / static_cast<double>(all.size())}};
}

nlohmann::json reader_speed(const std::string& file) {
  std::vector<Event> batch(1 << 16);
  uint64_t events = 0;
  const double t = best_of(3, [&] {
    auto r = io::open_reader(file);
    events = 0;
    while (size_t n = r->read(batch)) events += n;
  });
  return {{"file", file}, {"events", events}, {"events_per_s", events / t}};
}

}  // namespace edflow::bench
