// Reads the golden streams of ../shared/golden/ (gzip CSV) for the tests:
// the input events and the as-built per-event outputs. Kept here, small and
// test-only, so the tests do not depend on the io library.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/event.h"

namespace edflow::ref::test {

struct GoldenRow {
  int64_t i = 0;
  int sfast_corner = 0;
  int abmof_word = 0;
  int rotation = 0;
  int valid = 0;
  int ofx = 0, ofy = 0;  // 0 when not valid
};

// Paths of <shared>/golden/<name>.events.csv.gz and .hls.csv.gz.
std::string golden_path(const std::string& name, const std::string& kind);
// Throws std::runtime_error when a file is missing or malformed.
std::vector<Event> read_golden_events(const std::string& name);
std::vector<GoldenRow> read_golden_rows(const std::string& name);

}  // namespace edflow::ref::test
