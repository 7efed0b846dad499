// Events per second of every reader on a large generated file, one core.
// The files are written once into a temporary folder (removed at the end);
// each benchmark iteration reads its whole file from the page cache.
// Run: build-io/bench/io_readers [--events=N] [--dir=PATH] [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "bench/io/bench_files.h"
#include "io/replay_filter.h"

namespace {

using namespace edflow::io;

void read_file(benchmark::State& state, const std::string& path, uint64_t expected) {
  std::vector<edflow::Event> batch(1 << 16);
  uint64_t total = 0;
  for (auto _ : state) {
    auto r = open_reader(path);
    uint64_t n = 0;
    while (size_t got = r->read(batch)) n += got;
    if (n != expected) state.SkipWithError(fmt::format("read {} events, wrote {}", n, expected).c_str());
    benchmark::DoNotOptimize(batch.data());
    total += n;
  }
  state.SetItemsProcessed(static_cast<int64_t>(total));
  state.SetBytesProcessed(static_cast<int64_t>(std::filesystem::file_size(path)) * state.iterations());
}

// The replay adapter on top of the AEDAT 2.0 reader: window, crop, time scale
// and a rate cap all active, to show what the adapter itself costs.
void replay_file(benchmark::State& state, const std::string& path) {
  std::vector<edflow::Event> batch(1 << 16);
  uint64_t total = 0;
  for (auto _ : state) {
    ReplayOptions o;
    o.from_us = 1000;
    o.crop = Crop{10, 10, 320, 240};
    o.time_scale = 2;
    o.rate_cap_eps = 50e6;
    ReplayFilter f(open_reader(path), o);
    while (f.read(batch)) {
    }
    benchmark::DoNotOptimize(batch.data());
    total += f.replay_counts().read;
  }
  state.SetItemsProcessed(static_cast<int64_t>(total));
}

}  // namespace

int main(int argc, char** argv) {
  // Binary formats get --events events (default 20 M); text formats a tenth.
  // --dir=PATH keeps the files there (to inspect them, or measure memory).
  uint64_t events = 20'000'000;
  std::string keep_dir;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (a.starts_with("--events="))
      events = std::stoull(a.substr(9));
    else if (a.starts_with("--dir="))
      keep_dir = a.substr(6);
    else
      args.push_back(argv[i]);
  }
  int n_args = static_cast<int>(args.size());
  benchmark::Initialize(&n_args, args.data());
  auto dir = keep_dir.empty()
                 ? std::filesystem::temp_directory_path() / fmt::format("edflow_io_bench_{}", ::getpid())
                 : std::filesystem::path(keep_dir);
  std::filesystem::create_directories(dir);
  struct Case {
    Format format;
    const char* file;
    uint64_t events;
  };
  const Case cases[] = {
      {Format::Aedat2, "b.aedat", events},  {Format::Aedat31, "b.aedat3", events},
      {Format::Aedat4, "b.aedat4", events}, {Format::Evt2, "b.evt2", events},
      {Format::Evt3, "b.raw", events},      {Format::Dat, "b.dat", events},
      {Format::Hdf5, "b.h5", events},       {Format::RpgText, "b.txt", events / 10},
      {Format::Csv, "b.csv", events / 10},
  };
  for (const Case& c : cases) {
    const std::string path = (dir / c.file).string();
    edflow::io::bench::write_file(c.format, path, c.events);
    benchmark::RegisterBenchmark(fmt::format("read/{}", to_string(c.format)).c_str(),
                                 [path, n = c.events](benchmark::State& s) { read_file(s, path, n); })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(1.0);
  }
  const std::string aedat2 = (dir / "b.aedat").string();
  benchmark::RegisterBenchmark("replay/aedat2", [aedat2](benchmark::State& s) { replay_file(s, aedat2); })
      ->Unit(benchmark::kMillisecond)
      ->MinTime(1.0);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (keep_dir.empty()) std::filesystem::remove_all(dir);
  return 0;
}
