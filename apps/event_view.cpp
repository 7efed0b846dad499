#include "apps/event_view.h"

#include <algorithm>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace edflow::app {

namespace {

using nlohmann::json;

constexpr int kPanel = 300;   // side of a slice crop in the picture, pixels (about)
constexpr int kHeader = 70;   // rows of text above the scales
constexpr int kText = 340;    // width of the text column
constexpr int kGap = 16;

// A scale's crop: RB and SA with a margin, in that scale's pixels, and its
// magnification.
struct Crop {
  int x0, y0, side, zoom;
  cv::Point at(int x, int y, cv::Point origin) const { return {origin.x + (x - x0) * zoom, origin.y + (y - y0) * zoom}; }
};

Crop crop_of(const ScaleView& v) {
  const int x0 = std::min(v.rb.x0, v.sa.x0) - 3, y0 = std::min(v.rb.y0, v.sa.y0) - 3;
  const int side = std::max(std::max(v.rb.x1, v.sa.x1) - x0, std::max(v.rb.y1, v.sa.y1) - y0) + 4;
  return {x0, y0, side, std::max(2, kPanel / side)};
}

// The crop of a slice, counts 0..15 as grey, outside the sensor dark blue.
void draw_slice(cv::Mat& img, const cv::Mat& slice, const ScaleView& v, const Crop& c, cv::Point o) {
  for (int y = 0; y < c.side; ++y)
    for (int x = 0; x < c.side; ++x) {
      const int sx = c.x0 + x, sy = c.y0 + y;
      const bool in = sx >= 0 && sy >= 0 && sx < std::min(slice.cols, v.sensor_w) && sy < std::min(slice.rows, v.sensor_h);
      const cv::Scalar col = in ? cv::Scalar::all(std::min(255, 17 * slice.at<uint8_t>(sy, sx))) : cv::Scalar(80, 0, 0);
      cv::rectangle(img, {o.x + x * c.zoom, o.y + y * c.zoom}, {o.x + (x + 1) * c.zoom - 1, o.y + (y + 1) * c.zoom - 1},
                    col, cv::FILLED);
    }
}

// A box's outline on the pixels it covers; returns where (picture pixels).
json draw_box(cv::Mat& img, const Box& b, const Crop& c, cv::Point o, const cv::Scalar& colour, int thickness) {
  const cv::Point p0 = c.at(b.x0, b.y0, o), p1 = c.at(b.x1 + 1, b.y1 + 1, o) - cv::Point(1, 1);
  cv::rectangle(img, p0, p1, colour, thickness);
  return {{"slice", {b.x0, b.y0, b.x1, b.y1}}, {"image", {p0.x, p0.y, p1.x, p1.y}}};
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double size = 0.45, cv::Scalar col = {255, 255, 255}) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, size, col, 1, cv::LINE_AA);
}

json draw_scale(cv::Mat& img, const EventMatch& m, int s, int top) {
  const ScaleView& v = m.scales[static_cast<size_t>(s)];
  const Crop c = crop_of(v);
  const cv::Point ref_o(kGap, top + 20), tag_o(2 * kGap + kPanel, top + 20);
  text(img, fmt::format("scale {}: slice t-1 (RB)", s), {ref_o.x, top + 14});
  text(img, fmt::format("scale {}: slice t-2, matched against (SA, TB)", s), {tag_o.x, top + 14});
  draw_slice(img, v.reference, v, c, ref_o);
  draw_slice(img, v.target, v, c, tag_o);
  json j = {{"scale", s}, {"block", v.block}, {"event", {v.x, v.y}}, {"init", {v.init.dx, v.init.dy}},
            {"sad_limit", v.sad_limit}, {"inside", v.inside}, {"zoom", c.zoom}};
  j["rb"] = draw_box(img, v.rb, c, ref_o, kRbColour, 2);
  j["rb_on_target"] = draw_box(img, v.rb, c, tag_o, kRbColour, 1);
  j["sa"] = draw_box(img, v.sa, c, tag_o, kSaColour, 2);
  if (v.match.found()) j["tb"] = draw_box(img, v.tb, c, tag_o, kTbColour, 2);
  for (const cv::Point o : {ref_o, tag_o}) {  // the event's pixel
    const cv::Point p = c.at(v.x, v.y, o) + cv::Point(c.zoom / 2, c.zoom / 2);
    cv::drawMarker(img, p, {255, 0, 255}, cv::MARKER_CROSS, c.zoom + 4, 1);
  }
  const bool accepted = v.inside && v.match.found() && v.match.min_sad < v.sad_limit;
  j["best"] = {{"code", v.match.code}, {"found", v.match.found()}, {"min_sad", v.match.min_sad},
               {"dx", v.match.found() ? v.match.dx() : 0}, {"dy", v.match.found() ? v.match.dy() : 0}};
  j["accepted"] = accepted;
  const int tx = 3 * kGap + 2 * kPanel, ty = top + 40;
  text(img, fmt::format("scale {}: b = {}, event at ({}, {})", s, v.block, v.x, v.y), {tx, ty});
  text(img, fmt::format("initial offset ({:+d}, {:+d})", v.init.dx, v.init.dy), {tx, ty + 22});
  text(img, v.match.found() ? fmt::format("best offset ({:+d}, {:+d}), code 0x{:02x}", v.match.dx(), v.match.dy(),
                                          v.match.code)
                            : std::string("no minimum (code 0x3f)"),
       {tx, ty + 44});
  text(img, fmt::format("min SAD {} (limit {})", v.match.min_sad, v.sad_limit), {tx, ty + 66});
  text(img, fmt::format("SA inside the sensor: {}", v.inside ? "yes" : "no"), {tx, ty + 88});
  text(img, accepted ? "scale accepted" : "scale rejects the vector", {tx, ty + 110}, 0.45,
       accepted ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 0, 255));
  text(img, "RB", {tx, ty + 140}, 0.45, kRbColour);
  text(img, "SA", {tx + 40, ty + 140}, 0.45, kSaColour);
  text(img, "TB (best)", {tx + 80, ty + 140}, 0.45, kTbColour);
  text(img, "outside the sensor", {tx + 170, ty + 140}, 0.45, {200, 90, 90});
  return j;
}

}  // namespace

EventView draw_event(const EventMatch& m, const std::optional<RowResult>& row, const std::string& input_name) {
  const int row_h = kPanel + 40;
  int shown = 0;
  for (const auto& v : m.scales) shown += v.present;
  EventView out;
  out.image = cv::Mat(kHeader + shown * row_h, 3 * kGap + 2 * kPanel + kText, CV_8UC3, cv::Scalar::all(0));
  const auto& r = m.result;
  text(out.image, fmt::format("{} event {} at ({}, {}), t {} us, {}; write slot t = {}", input_name, m.index, m.event.x,
                              m.event.y, m.event.t_us, m.corner ? "corner" : "not a corner", m.slot), {kGap, 20});
  text(out.image, fmt::format("reference model: word 0x{:03x}, {}", r.word,
                              r.valid ? fmt::format("vector ({:+d}, {:+d})", r.ofx, r.ofy)
                                      : std::string(r.rotation ? "rotation, no vector" : "no vector")), {kGap, 42});
  out.boxes = {{"index", m.index}, {"x", m.event.x}, {"y", m.event.y}, {"t_us", m.event.t_us},
               {"corner", m.corner}, {"matched", m.matched}, {"slot", m.slot},
               {"result", {{"word", r.word}, {"valid", r.valid}, {"rotation", r.rotation}, {"ofx", r.ofx},
                           {"ofy", r.ofy}}},
               {"scales", json::array()}};
  if (row) {
    const bool same = row->word == r.word && row->valid == r.valid && row->ofx == r.ofx && row->ofy == r.ofy;
    text(out.image, fmt::format("run's row: word 0x{:03x}, {} -> {}", row->word,
                                row->valid ? fmt::format("vector ({:+d}, {:+d})", row->ofx, row->ofy) : "no vector",
                                same ? "the same" : "DIFFERENT from the reference"), {kGap, 62}, 0.45,
         same ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 255));
    out.boxes["row"] = {{"word", row->word}, {"valid", row->valid}, {"ofx", row->ofx}, {"ofy", row->ofy},
                        {"same_as_reference", same}};
  }
  int top = kHeader;
  for (int s = 2; s >= 0; --s) {
    if (!m.scales[static_cast<size_t>(s)].present) continue;
    out.boxes["scales"].push_back(draw_scale(out.image, m, s, top));
    top += row_h;
  }
  return out;
}

}  // namespace edflow::app
