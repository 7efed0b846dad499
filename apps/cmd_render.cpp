// edflow-vp render: pictures of a run's flow. Reads the recording the run
// replayed and the run's --rows (or `golden --out`) file, and writes one PNG
// per slice (a new frame at each slice rotation, as the hardware's slices)
// or per time step: the events, the corners, and the flow vectors as
// arrows coloured by direction (apps/flow_render.h); --video puts the same
// frames into one video file (apps/video_output.h). --event N draws instead
// what ABMOF matched for event N (apps/event_view.h, render_event.cpp).
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "apps/command.h"
#include "apps/flow_render.h"
#include "apps/render_options.h"
#include "apps/video_output.h"
#include "common/output_guard.h"
#include "io/event_stream.h"
#include "platforms/davis346zynq/pl/png_file.h"

namespace edflow::app {

// The result columns of one row (i,sfast_corner,abmof_word,rotation,valid,ofx,ofy);
// false at the end. Empty ABMOF columns (SFAST's filter mode) read as no flow.
bool next_row(std::istream& in, const std::string& path, uint64_t line, uint64_t want, RowResult& r) {
  std::string s;
  if (!std::getline(in, s)) return false;
  std::stringstream ss(s);
  std::string c[7];
  for (auto& cell : c) std::getline(ss, cell, ',');
  try {
    if (std::stoull(c[0]) != want)
      throw std::invalid_argument(fmt::format("row for event {}, expected {}", c[0], want));
    r.corner = c[1] == "1";
    r.word = c[2].empty() ? 0 : std::stoi(c[2]);
    r.rotation = c[3] == "1";
    r.valid = c[4] == "1";
    r.ofx = c[5].empty() ? 0 : std::stoi(c[5]);
    r.ofy = c[6].empty() ? 0 : std::stoi(c[6]);
  } catch (const std::exception& e) {
    throw std::invalid_argument(fmt::format("{}:{}: not a row of i,sfast_corner,abmof_word,rotation,valid,"
                                            "ofx,ofy ({}): '{}'", path, line, e.what(), s));
  }
  return true;
}

std::ifstream open_rows(const std::string& path) {
  std::ifstream rows(path);
  if (!rows) throw std::invalid_argument("--rows: cannot read " + path);
  std::string header;
  std::getline(rows, header);
  if (header.rfind("i,sfast_corner,abmof_word", 0) != 0)
    throw std::invalid_argument(path + ": not a --rows file (its header is '" + header + "')");
  return rows;
}

}  // namespace edflow::app

namespace {

namespace fs = std::filesystem;
using namespace edflow::app;

int render(const RenderOptions& o) {
  std::ifstream rows = open_rows(o.rows);
  auto reader = edflow::io::open_reader(o.input);
  const auto& info = reader->info();
  const int w = info.width ? info.width : 346, h = info.height ? info.height : 260;
  if (!o.out.empty()) fs::create_directories(o.out);
  std::optional<VideoOutput> video;
  if (!o.video.empty()) video.emplace(o.video, o.fps);
  std::vector<edflow::Event> batch(4096);
  FlowFrame frame(w, h, o.scale);
  size_t frames = 0;
  uint64_t index = 0, line = 1;
  int64_t start_us = -1, last_us = 0, first_us = -1;  // captions: times after the first event
  const auto flush = [&](const char* why) {
    if (frame.empty() || frames >= o.max_frames) return;
    const std::string caption =
        fmt::format("{} {}: {:.1f}-{:.1f} ms", fs::path(o.input).filename().string(), why, (start_us - first_us) / 1e3,
                    (last_us - first_us) / 1e3);
    const cv::Mat image = frame.draw(caption);
    const std::string path = fmt::format("{}/frame_{:05}.png", o.out, frames++);
    if (!o.out.empty() && !edflow::davis::write_png(path, image)) throw std::runtime_error("cannot write " + path);
    if (video) video->add(image);
    frame = FlowFrame(w, h, o.scale);
  };
  bool more = true;
  while (more && frames < o.max_frames) {
    const size_t n = reader->read(batch);
    if (n == 0) break;
    for (size_t k = 0; k < n && more; ++k, ++index) {
      RenderedEvent r{batch[k]};
      RowResult row;
      if (!(more = next_row(rows, o.rows, ++line, index, row))) break;
      r.corner = row.corner, r.valid = row.valid, r.ofx = row.ofx, r.ofy = row.ofy;
      if (start_us < 0) start_us = first_us = r.e.t_us;
      const bool step_over = o.step_us > 0 && r.e.t_us - start_us >= o.step_us;
      if ((o.step_us == 0 && row.rotation) || step_over) {
        flush(o.step_us > 0 ? "time step" : "slice");
        start_us = r.e.t_us;
      }
      last_us = r.e.t_us;
      frame.add(r);
    }
  }
  flush(o.step_us > 0 ? "time step" : "slice (to the end)");
  if (!o.out.empty()) fmt::print("{} frames of {} events -> {}/frame_*.png\n", frames, index, o.out);
  if (video && frames) {
    video->commit();
    fmt::print("{} frames ({}x{}, {:g} frames/s) -> {}\n", video->frames(), video->size().width,
               video->size().height, o.fps, o.video);
  }
  return frames ? 0 : 1;
}

std::function<int()> setup(CLI::App& sub) {
  auto o = std::make_shared<RenderOptions>();
  sub.add_option("--input,-i", o->input, "the recording the run replayed (no --from/--crop)")->required();
  sub.add_option("--rows", o->rows, "the run's --rows file (or golden --out); with --event: optional, compared");
  sub.add_option("--out,-o", o->out, "directory for frame_NNNNN.png (with --event: event_N.png and .json)");
  sub.add_option("--video", o->video, "also write the frames as one video: NAME.avi (Motion-JPEG) or NAME.mp4");
  sub.add_option("--fps", o->fps, "frames per second of --video (default 10)")->check(CLI::Range(0.01, 1000.0));
  sub.add_option("--step-us", o->step_us, "a frame per this many us of events (default: a frame per slice)")
      ->check(CLI::Range(0.0, 1e12));
  sub.add_option("--scale", o->scale, "pixels per sensor pixel (default 2)")->check(CLI::Range(1, 8));
  sub.add_option("--max-frames", o->max_frames, "at most this many frames (default 200)")->check(CLI::Range(1, 1000000));
  sub.add_option("--event", o->event,
                 "draw what ABMOF matched for this event index (per scale: RB, SA, best TB, SAD), "
                 "from the untimed reference replayed to it")
      ->check(CLI::Range(int64_t{0}, int64_t{1} << 40));
  sub.add_option("--variant", o->params.variant, "--event: the reference's variant, as the run's (as-built, thesis)")
      ->check(CLI::IsMember({"as-built", "thesis"}));
  sub.add_option("--config,-c", o->params.config_file, "--event: TOML file of parameters, as the run's");
  sub.add_option("--set", o->params.assignments, "--event: name=value, as the run's --set (repeatable)");
  return [o]() {
    edflow::output::PathCheck c;
    c.input(o->input, "--input").input(o->rows, "--rows").input(o->params.config_file, "--config");
    c.output(o->video, "--video").output_folder(o->out, "--out");
    c.check();
    if (o->event >= 0) return render_event(*o);
    if (o->rows.empty()) throw std::invalid_argument("give --rows (the run's per-event results)");
    if (o->out.empty() && o->video.empty()) throw std::invalid_argument("give --out DIR, --video FILE or both");
    if (!o->video.empty()) VideoOutput(o->video, o->fps);  // a bad name is an error before any work
    return render(*o);
  };
}

const RegisterCommand reg{"render",
                          "draw a run's flow vectors over its event slices (PNG, video), or one event's match", setup};

}  // namespace
