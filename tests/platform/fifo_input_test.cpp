// A named pipe as the input of `run`: read once, whole. Before, the run
// opened it twice (format detection, then the reader): the first open took
// the first bytes and the second blocked in open() for ever once the
// writer had closed.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/spawn_tool.h"

using nlohmann::json;
namespace fs = std::filesystem;

TEST(FifoInput, ANamedPipeIsReadOnceAndWhole) {
  std::signal(SIGPIPE, SIG_IGN);  // the old run closed its end early
  const fs::path dir = fs::temp_directory_path() / ("edflow_fifo_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path pipe = dir / "events.csv", report = dir / "report.json";
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
  // More than the format detection's first 4096 bytes.
  std::string text = "# sensor_size 346 260\nt_us,x,y,p\n";
  const int n = 3000;
  for (int i = 0; i < n; ++i) text += std::to_string(i * 3) + "," + std::to_string(i % 346) + ",7,1\n";
  std::thread writer([&] {
    const int fd = ::open(pipe.c_str(), O_WRONLY);
    if (fd < 0) return;
    for (size_t off = 0; off < text.size();) {
      const ssize_t w = ::write(fd, text.data() + off, text.size() - off);
      if (w <= 0) break;
      off += static_cast<size_t>(w);
    }
    ::close(fd);
  });
  const auto r = edflow::test::spawn_edflow({"run", "--quiet", "--input", pipe.string(), "--report",
                                             report.string()},
                                            {.limit_s = 20});
  if (r.timed_out) {  // the writer may still wait for a reader: give it one
    const int fd = ::open(pipe.c_str(), O_RDONLY | O_NONBLOCK);
    if (fd >= 0) ::close(fd);
  }
  writer.join();
  ASSERT_FALSE(r.timed_out) << "run blocked on the named pipe";
  EXPECT_TRUE(r.exited && r.exit_code == 0) << "exit " << r.exit_code;
  std::ifstream f(report);
  const json j = json::parse(f, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << "no report";
  EXPECT_EQ(j["run"]["events_in"].get<uint64_t>(), static_cast<uint64_t>(n));
  EXPECT_EQ(j["input"]["path"], pipe.string());
  EXPECT_EQ(j["input"]["bytes"].get<uint64_t>(), text.size());
  EXPECT_EQ(j["input"]["sha256"].get<std::string>().size(), 64u);
  fs::remove_all(dir);
}
