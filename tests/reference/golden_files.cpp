#include "tests/reference/golden_files.h"

#include <zlib.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace edflow::ref::test {

namespace {
// Splits a CSV line into integer fields; an empty field reads as 0.
std::vector<int64_t> fields(const char* line) {
  std::vector<int64_t> out;
  const char* p = line;
  for (;;) {
    char* end = nullptr;
    long long v = std::strtoll(p, &end, 10);
    out.push_back(end == p ? 0 : v);
    p = end;
    while (*p && *p != ',') ++p;
    if (*p != ',') break;
    ++p;
  }
  return out;
}

template <class F>
void for_each_line(const std::string& path, F&& f) {
  std::unique_ptr<gzFile_s, int (*)(gzFile)> gz(gzopen(path.c_str(), "rb"), gzclose);
  if (!gz) throw std::runtime_error("cannot open " + path);
  char buf[256];
  bool header = true;
  while (gzgets(gz.get(), buf, sizeof buf)) {
    if (header) {
      header = false;
      continue;
    }
    f(fields(buf));
  }
}
}  // namespace

std::string golden_path(const std::string& name, const std::string& kind) {
  return std::string(EDFLOW_SHARED_DIR) + "/golden/" + name + "." + kind + ".csv.gz";
}

std::vector<Event> read_golden_events(const std::string& name) {
  std::vector<Event> ev;
  for_each_line(golden_path(name, "events"), [&](const std::vector<int64_t>& f) {
    if (f.size() < 5) throw std::runtime_error("short events row in " + name);
    ev.push_back(Event{f[1], static_cast<uint16_t>(f[2]), static_cast<uint16_t>(f[3]),
                       static_cast<uint8_t>(f[4])});
  });
  return ev;
}

std::vector<GoldenRow> read_golden_rows(const std::string& name) {
  std::vector<GoldenRow> rows;
  for_each_line(golden_path(name, "hls"), [&](const std::vector<int64_t>& f) {
    if (f.size() < 5) throw std::runtime_error("short hls row in " + name);
    GoldenRow r;
    r.i = f[0];
    r.sfast_corner = static_cast<int>(f[1]);
    r.abmof_word = static_cast<int>(f[2]);
    r.rotation = static_cast<int>(f[3]);
    r.valid = static_cast<int>(f[4]);
    r.ofx = f.size() > 5 ? static_cast<int>(f[5]) : 0;
    r.ofy = f.size() > 6 ? static_cast<int>(f[6]) : 0;
    rows.push_back(r);
  });
  return rows;
}

}  // namespace edflow::ref::test
