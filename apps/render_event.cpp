// `edflow-vp render --event N --out DIR`: DIR/event_N.png, the picture of
// what ABMOF matched for event N (apps/event_view.h), and DIR/event_N.json,
// the boxes' places and the figures drawn. With --rows the run's row for the
// event is shown beside the reference's result, and a difference is said
// in the picture and on stderr (exit 1).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "apps/render_options.h"
#include "common/output_file.h"
#include "platforms/davis346zynq/pl/png_file.h"
#include "sim/report.h"

namespace edflow::app {

namespace {

std::optional<RowResult> row_of(const std::string& path, int64_t index) {
  if (path.empty()) return std::nullopt;
  std::ifstream rows = open_rows(path);
  std::string skip;
  for (int64_t i = 0; i < index; ++i)
    if (!std::getline(rows, skip))
      throw std::invalid_argument(fmt::format("--rows {}: no row for event {} (it has {} rows)", path, index, i));
  RowResult r;
  if (!next_row(rows, path, static_cast<uint64_t>(index) + 2, static_cast<uint64_t>(index), r))
    throw std::invalid_argument(fmt::format("--rows {}: no row for event {}", path, index));
  return r;
}

}  // namespace

int render_event(const RenderOptions& o) {
  if (o.out.empty()) throw std::invalid_argument("--event: give --out DIR for event_N.png and event_N.json");
  if (!o.video.empty()) throw std::invalid_argument("--event draws one picture: --video does not apply");
  const std::optional<RowResult> row = row_of(o.rows, o.event);
  davis::PlatformConfig camera;
  ParamTree tree;
  davis::configure(camera, tree, o.params);
  const ref::EdflowConfig cfg{camera.edflow.sfast, camera.edflow.abmof, 0, 0};
  const EventMatch m = match_event(o.input, o.event, cfg);
  if (!m.matched)
    throw std::invalid_argument(fmt::format(
        "--event {}: not a corner (SFAST's flag is 0), so ABMOF matched nothing for it; pick a row with "
        "sfast_corner 1", o.event));
  const EventView v = draw_event(m, row, std::filesystem::path(o.input).filename().string());
  std::filesystem::create_directories(o.out);
  const std::string base = fmt::format("{}/event_{}", o.out, o.event);
  if (!davis::write_png(base + ".png", v.image)) throw std::runtime_error("cannot write " + base + ".png");
  output::write_file(base + ".json", sim::dump_json(v.boxes) + "\n");
  fmt::print("event {}: {} -> {}.png, {}.json\n", o.event,
             m.result.valid ? fmt::format("vector ({:+d}, {:+d})", m.result.ofx, m.result.ofy) : "no vector", base,
             base);
  if (row && !v.boxes["row"]["same_as_reference"].get<bool>()) {
    std::cerr << fmt::format("edflow-vp render: event {}: the run's row (word {}) differs from the reference's "
                             "result (word {}): give the run's parameters (--set, --variant, -c) here too; register "
                             "writes at run time (--script, --usb-control) the reference does not replay\n", o.event, row->word, m.result.word);
    return 1;
  }
  return 0;
}

}  // namespace edflow::app
