// edflow-vp render: pictures of a run's flow. Reads the recording the run
// replayed and the run's --rows (or `golden --out`) file, and writes one PNG
// per slice (a new frame at each slice rotation, as the hardware's slices)
// or per time step: the events, the corners, and the flow vectors as
// arrows coloured by direction (apps/flow_render.h).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "apps/command.h"
#include "apps/flow_render.h"
#include "io/event_stream.h"
#include "platforms/davis346zynq/pl/png_file.h"

namespace {

namespace fs = std::filesystem;
using edflow::app::FlowFrame;
using edflow::app::RenderedEvent;

struct RenderOptions {
  std::string input, rows, out;
  double step_us = 0;  // 0: a frame per slice
  int scale = 2;
  size_t max_frames = 200;
};

// The result columns of one row (i,sfast_corner,abmof_word,rotation,valid,ofx,ofy);
// false at the end. Empty ABMOF columns (SFAST's filter mode) read as no flow.
bool next_row(std::istream& in, const std::string& path, uint64_t line, uint64_t want, RenderedEvent& r,
              bool& rotation) {
  std::string s;
  if (!std::getline(in, s)) return false;
  std::stringstream ss(s);
  std::string c[7];
  for (auto& cell : c) std::getline(ss, cell, ',');
  try {
    if (std::stoull(c[0]) != want)
      throw std::invalid_argument(fmt::format("row for event {}, expected {}", c[0], want));
    r.corner = c[1] == "1";
    rotation = c[3] == "1";
    r.valid = c[4] == "1";
    r.ofx = c[5].empty() ? 0 : std::stoi(c[5]);
    r.ofy = c[6].empty() ? 0 : std::stoi(c[6]);
  } catch (const std::exception& e) {
    throw std::invalid_argument(fmt::format("{}:{}: not a row of i,sfast_corner,abmof_word,rotation,valid,"
                                            "ofx,ofy ({}): '{}'", path, line, e.what(), s));
  }
  return true;
}

int render(const RenderOptions& o) {
  std::ifstream rows(o.rows);
  if (!rows) throw std::invalid_argument("--rows: cannot read " + o.rows);
  std::string header;
  std::getline(rows, header);
  if (header.rfind("i,sfast_corner,abmof_word", 0) != 0)
    throw std::invalid_argument(o.rows + ": not a --rows file (its header is '" + header + "')");
  auto reader = edflow::io::open_reader(o.input);
  const auto& info = reader->info();
  const int w = info.width ? info.width : 346, h = info.height ? info.height : 260;
  fs::create_directories(o.out);
  std::vector<edflow::Event> batch(4096);
  FlowFrame frame(w, h, o.scale);
  size_t frames = 0;
  uint64_t index = 0, line = 1;
  int64_t start_us = -1, last_us = 0, first_us = -1;  // captions: times after the first event
  const auto flush = [&](const char* why) {
    if (frame.empty() || frames >= o.max_frames) return;
    const std::string path = fmt::format("{}/frame_{:05}.png", o.out, frames++);
    const std::string caption =
        fmt::format("{} {}: {:.1f}-{:.1f} ms", fs::path(o.input).filename().string(), why, (start_us - first_us) / 1e3,
                    (last_us - first_us) / 1e3);
    if (!edflow::davis::write_png(path, frame.draw(caption))) throw std::runtime_error("cannot write " + path);
    frame = FlowFrame(w, h, o.scale);
  };
  bool more = true;
  while (more && frames < o.max_frames) {
    const size_t n = reader->read(batch);
    if (n == 0) break;
    for (size_t k = 0; k < n && more; ++k, ++index) {
      RenderedEvent r{batch[k]};
      bool rotation = false;
      if (!(more = next_row(rows, o.rows, ++line, index, r, rotation))) break;
      if (start_us < 0) start_us = first_us = r.e.t_us;
      const bool step_over = o.step_us > 0 && r.e.t_us - start_us >= o.step_us;
      if ((o.step_us == 0 && rotation) || step_over) {
        flush(o.step_us > 0 ? "time step" : "slice");
        start_us = r.e.t_us;
      }
      last_us = r.e.t_us;
      frame.add(r);
    }
  }
  flush(o.step_us > 0 ? "time step" : "slice (to the end)");
  fmt::print("{} frames of {} events -> {}/frame_*.png\n", frames, index, o.out);
  return frames ? 0 : 1;
}

std::function<int()> setup(CLI::App& sub) {
  auto o = std::make_shared<RenderOptions>();
  sub.add_option("--input,-i", o->input, "the recording the run replayed (no --from/--crop)")->required();
  sub.add_option("--rows", o->rows, "the run's --rows file (or golden --out)")->required();
  sub.add_option("--out,-o", o->out, "directory for frame_NNNNN.png")->required();
  sub.add_option("--step-us", o->step_us, "a frame per this many us of events (default: a frame per slice)")
      ->check(CLI::Range(0.0, 1e12));
  sub.add_option("--scale", o->scale, "pixels per sensor pixel (default 2)")->check(CLI::Range(1, 8));
  sub.add_option("--max-frames", o->max_frames, "at most this many frames (default 200)")->check(CLI::Range(1, 1000000));
  return [o]() { return render(*o); };
}

const edflow::app::RegisterCommand reg{"render", "draw a run's flow vectors over its event slices (PNG)", setup};

}  // namespace
