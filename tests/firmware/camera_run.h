// The end-to-end firmware tests' common step: one run of the whole camera
// in its own process (SystemC elaborates once per process), with the side
// files a test writes (console script, USB control script) named after the
// run and the process, so parallel ctest processes never share a file.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "platforms/davis346zynq/run_platform.h"

namespace edflow::test {

// setup fills the request; `stem` is a unique path prefix for its files.
// Returns {"ok", "error", "report", "rows"}; the run's files are removed.
nlohmann::json run_camera(const std::string& name,
                          const std::function<void(davis::RunRequest&, const std::string& stem)>& setup);

// Writes text to path (a script the run reads).
void write_file(const std::string& path, const std::string& text);

// Event times of a recording relative to its first event, in file order
// (the rows' order).
std::vector<int64_t> event_times(const std::string& input);

}  // namespace edflow::test
