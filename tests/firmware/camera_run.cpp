#include "tests/firmware/camera_run.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/event.h"
#include "io/event_stream.h"
#include "tests/support/isolated.h"

namespace edflow::test {

namespace {
std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}
}  // namespace

void write_file(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

nlohmann::json run_camera(const std::string& name,
                          const std::function<void(davis::RunRequest&, const std::string& stem)>& setup) {
  auto r = run_isolated([&] {
    davis::RunRequest req;
    req.progress = false;
    const std::string stem = std::string(EDFLOW_BINARY_DIR) + "/" + name + "_" + std::to_string(::getpid());
    req.rows_output = stem + ".rows.csv";
    setup(req, stem);
    auto res = davis::run_platform(req);
    nlohmann::json out{{"ok", res.ok}, {"error", res.error}, {"report", res.report}, {"rows", lines_of(req.rows_output)}};
    for (const std::string* f : {&req.rows_output, &req.console_script, &req.usb_control})
      if (!f->empty() && f->rfind(stem, 0) == 0) std::filesystem::remove(*f);
    return out;
  }, 300);
  EXPECT_TRUE(r.ok) << r.error;
  return r.value;
}

std::vector<int64_t> event_times(const std::string& input) {
  auto reader = io::open_reader(input);
  std::vector<int64_t> t;
  std::vector<Event> buf(4096);
  while (size_t n = reader->read(buf))
    for (size_t i = 0; i < n; ++i) t.push_back(buf[i].t_us);
  const int64_t t0 = t.empty() ? 0 : t.front();
  for (auto& v : t) v -= t0;
  return t;
}

}  // namespace edflow::test
