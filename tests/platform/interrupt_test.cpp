// Ctrl-C during `edflow-vp run` ends the run cleanly: exit status 130 and a
// report of what was simulated, marked interrupted.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/event_stream.h"
#include "tests/support/spawn_tool.h"

namespace fs = std::filesystem;

TEST(Interrupt, CtrlCWritesAnInterruptedReport) {
  const fs::path dir = fs::temp_directory_path() / ("edflow_int_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path input = dir / "long.aedat", report = dir / "report.json";
  const uint64_t n = 4'000'000;
  {
    edflow::io::StreamInfo info;
    info.width = 346;
    info.height = 260;
    auto w = edflow::io::open_writer(input.string(), info, edflow::io::Format::Aedat2);
    std::vector<edflow::Event> batch(10000);
    for (uint64_t i = 0; i < n; i += batch.size()) {
      for (size_t k = 0; k < batch.size(); ++k) {
        const uint64_t j = i + k;
        batch[k] = {static_cast<int64_t>(j / 2), static_cast<uint16_t>(j % 346),
                    static_cast<uint16_t>((j / 346) % 260), static_cast<uint8_t>(j & 1)};
      }
      w->write(batch);
    }
    w->close();
  }
  edflow::test::SpawnOptions ctrl_c;
  ctrl_c.send_signal = SIGINT;
  ctrl_c.signal_after_s = 0.7;
  const auto s = edflow::test::spawn_edflow({"run", "--input", input.string(), "--report", report.string(), "--quiet"},
                                            ctrl_c);
  ASSERT_TRUE(s.exited);
  EXPECT_EQ(s.exit_code, 130);
  std::ifstream f(report);
  ASSERT_TRUE(f.good()) << "no report written";
  const auto j = nlohmann::json::parse(f);
  EXPECT_EQ(j["run"]["status"], "interrupted");
  const auto done = j["run"]["events_in"].get<uint64_t>();
  EXPECT_GT(done, 0u);
  EXPECT_LT(done, n);
  // What was read was simulated to the end: nothing is lost inside.
  EXPECT_EQ(j["output"]["host"]["events"].get<uint64_t>(), done);
  fs::remove_all(dir);
}
