// A long silence in a recording is sent as the hardware sends it: the
// 15-bit timestamp keeps wrapping (every 32.768 ms) and each wrap word
// carries up to 4095 wraps, so a gap of any length takes as many wrap words
// as it needs. Before, gaps past 10 wrap words (22.4 minutes, or any
// recording at --time-scale 1e-9) ended the run with an uncaught exception.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "platforms/davis346zynq/pl/usb_word_format.h"
#include "tests/support/run_tool.h"

using namespace edflow;
namespace fs = std::filesystem;

namespace {

constexpr int64_t kUsPerMinute = 60'000'000;

// The events the host decodes from the words the packer makes for `in`.
std::vector<Event> round_trip(const std::vector<Event>& in, uint64_t* wrap_words = nullptr) {
  davis::UsbWordPacker packer;
  davis::UsbWordDecoder decoder;
  std::vector<Event> out;
  uint64_t wraps = 0;
  for (const Event& e : in) {
    const auto words = packer.pack(e, true, davis::kNoResult);
    for (uint64_t k = 0; k < words.total(); ++k) {
      const uint16_t w = words.at(k);
      wraps += (w >> 12) == 7;
      const auto d = decoder.feed(w);
      if (d.is_event) out.push_back(d.ev);
    }
  }
  if (wrap_words) *wrap_words = wraps;
  return out;
}

TEST(UsbGap, AnyGapIsSentAsEnoughWrapWords) {
  const int64_t wrap = 1 << 15;
  for (const int64_t gap : {int64_t{1}, wrap, 4095 * wrap, 4096 * wrap, (10 * 4095 + 1) * wrap,
                            36 * kUsPerMinute, 60 * kUsPerMinute,
                            int64_t{18'000'000'000'000}}) {  // the longest replayable stream: 213 days
    const std::vector<Event> in = {{5, 1, 2, 1}, {9, 3, 2, 0}, {9 + gap, 4, 7, 1}, {9 + gap + 3, 4, 8, 0}};
    uint64_t wrap_words = 0;
    EXPECT_EQ(round_trip(in, &wrap_words), in) << "gap " << gap << " us";
    const uint64_t wraps = static_cast<uint64_t>((9 + gap) / wrap - 9 / wrap);
    EXPECT_EQ(wrap_words, (wraps + 4094) / 4095) << "gap " << gap << " us";
  }
}

TEST(UsbGap, TimeGoingBackIsAClearError) {
  davis::UsbWordPacker packer;
  packer.pack({int64_t{1} << 20, 1, 1, 1}, false, 0);
  try {
    packer.pack({5, 1, 1, 1}, false, 0);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("5 us"), std::string::npos) << e.what();
  }
}

struct Files {
  fs::path dir = fs::temp_directory_path() / ("edflow_gap_" + std::to_string(::getpid()));
  Files() { fs::create_directories(dir); }
  ~Files() { fs::remove_all(dir); }
};

void write_csv(const fs::path& p, const std::vector<Event>& events) {
  std::ofstream f(p);
  f << "# sensor_size 346 260\nt_us,x,y,p\n";
  for (const Event& e : events) f << e.t_us << ',' << e.x << ',' << e.y << ',' << int(e.p) << '\n';
}

std::vector<Event> read_csv(const fs::path& p) {
  std::ifstream f(p);
  std::string line;
  std::vector<Event> out;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] < '0' || line[0] > '9') continue;
    long long i = 0, t = 0;
    int x = 0, y = 0, pol = 0;  // the CSV writer's `i,t_us,x,y,p`
    if (std::sscanf(line.c_str(), "%lld,%lld,%d,%d,%d", &i, &t, &x, &y, &pol) == 5)
      out.push_back({t, static_cast<uint16_t>(x), static_cast<uint16_t>(y), static_cast<uint8_t>(pol)});
  }
  return out;
}

// The whole platform: a recording with a 36-minute silence runs to the end
// and the host receives every event at its time.
TEST(UsbGap, ARunOverAnHourOfSilenceDeliversEveryEvent) {
  Files files;
  std::vector<Event> in;
  for (int64_t base : {int64_t{0}, 36 * kUsPerMinute, 97 * kUsPerMinute})
    for (int i = 0; i < 20; ++i) in.push_back({base + i * 7, static_cast<uint16_t>(40 + i), 30, uint8_t(i & 1)});
  write_csv(files.dir / "in.csv", in);
  const auto r = test::run_edflow("--input " + (files.dir / "in.csv").string() + " --host-output " +
                                  (files.dir / "host.csv").string());
  EXPECT_EQ(r["run"]["status"], "completed");
  EXPECT_EQ(read_csv(files.dir / "host.csv"), in);
}

// --time-scale 1e-9 turns 5 us into 5000 s between events.
TEST(UsbGap, AVerySlowReplayRuns) {
  Files files;
  std::vector<Event> in;
  for (int i = 0; i < 6; ++i) in.push_back({i * 5, static_cast<uint16_t>(10 + i), 20, 1});
  write_csv(files.dir / "in.csv", in);
  const auto r = test::run_edflow("--input " + (files.dir / "in.csv").string() + " --time-scale 1e-9" +
                                  " --host-output " + (files.dir / "host.csv").string());
  EXPECT_EQ(r["run"]["status"], "completed");
  const auto out = read_csv(files.dir / "host.csv");
  ASSERT_EQ(out.size(), in.size());
  for (size_t i = 0; i < in.size(); ++i) EXPECT_EQ(out[i].t_us, in[i].t_us * 1'000'000'000) << i;
}

}  // namespace
