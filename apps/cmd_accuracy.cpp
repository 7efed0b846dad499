// edflow-vp accuracy --input EVENTS [--gt GT|imu] --mode dense,sfast,efast:
// runs the events through ABMOF (dense, or at SFAST or EFAST corners) from
// edflow_reference, or scores what the camera delivered (--rows of a timed
// run, --host flow file), against per-event ground truth or the IMU's
// rotational flow (metrics/accuracy_sources.h): JSON, CSV, per-slice CSV,
// a Markdown table. Figures without ground truth print as n/a (null).
#include <chrono>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "apps/command.h"
#include "common/output_file.h"
#include "common/output_guard.h"
#include "io/event_stream.h"
#include "metrics/accuracy_sources.h"

namespace edflow::app {
namespace {

struct AccuracyOptions {
  metrics::AccuracySource src;
  std::string variant = "as-built", json, csv, slices_csv, flow_csv, markdown, label, rows, host, time = "file";
  std::string chip;
  uint16_t width = 0, height = 0;
  std::vector<std::string> modes{"dense"};
  std::vector<std::string> sets;
  double outlier_px = 3.0, outlier_fraction = 0.05;
  int64_t score_from_us = 0;
};

struct ModeResult {
  std::string label;
  metrics::AccuracyReport acc;
  std::optional<metrics::AccuracyReport> instantaneous;  // IMU truth at the event's time
  bool processed_known = true;
  nlohmann::json extra = nlohmann::json::object();
  nlohmann::json slices;
  double wall_s = 0;
};

// Slice statistics for the report: exposure, k and d_avg (Fig. 6.19).
struct SliceSummary {
  std::vector<metrics::SliceRecord> all;
  nlohmann::json to_json() const {
    if (all.empty()) return {{"count", 0}};
    double dur = 0, dmin = 1e300, dmax = 0, dist = 0, late = 0;
    int kmin = 1 << 30, kmax = 0;
    size_t with = 0, late_n = 0;
    for (size_t i = 0; i < all.size(); ++i) {
      const auto& s = all[i];
      const double d = double(s.span.duration_us());
      dur += d, dmin = std::min(dmin, d), dmax = std::max(dmax, d);
      kmin = std::min(kmin, s.k), kmax = std::max(kmax, s.k);
      if (s.vectors) {
        dist += s.mean_distance_px, ++with;
        if (i >= all.size() / 2) late += s.mean_distance_px, ++late_n;
      }
    }
    return {{"count", all.size()},
            {"duration_us", {{"mean", dur / double(all.size())}, {"min", dmin}, {"max", dmax}}},
            {"k", {{"first", all.front().k}, {"last", all.back().k}, {"min", kmin}, {"max", kmax}}},
            {"mean_distance_px", {{"all_slices", with ? dist / double(with) : 0.0},
                                  {"second_half", late_n ? late / double(late_n) : 0.0}}}};
  }
};

// The per-slice and per-vector CSV rows of one scoring, under its label.
void attach_outputs(metrics::FlowScoring& run, const std::string& label, SliceSummary& summary,
                    std::ostream* slices_out, std::ostream* flow_out) {
  run.on_slice = [&summary, slices_out, label](const metrics::SliceRecord& s) {
    summary.all.push_back(s);
    if (slices_out)
      *slices_out << fmt::format("{},{},{},{},{},{},{},{},{},{:.4f},{:.3f},{:.3f}\n", label, s.index,
                                 s.span.first_us, s.span.last_us, s.span.duration_us(), s.span.events, s.k,
                                 s.feedback_k, s.vectors, s.mean_distance_px, s.gt_speed_pps, s.flow_speed_pps);
  };
  if (flow_out)
    run.on_flow = [flow_out, label](const metrics::FlowEvent& f) {
      *flow_out << fmt::format("{},{},{},{},{},{:d},{:.3f},{:.3f},{:.3f},{:.3f},{:.1f}\n", label, f.ev.t_us,
                               f.ev.x, f.ev.y, int(f.ev.p), f.corner, f.sample.vx_pps, f.sample.vy_pps,
                               f.sample.gx_pps, f.sample.gy_pps, f.sample.interval_s * 1e6);
    };
}

ModeResult finish(metrics::FlowScoring& run, const std::string& label, const SliceSummary& summary,
                  std::chrono::steady_clock::time_point t0) {
  ModeResult res;
  res.label = label;
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.acc = run.report();
  res.instantaneous = run.report_instantaneous();
  res.slices = summary.to_json();
  if (res.instantaneous) res.extra["vectors_outside_imu"] = run.outside_imu();
  return res;
}

ModeResult run_mode(const AccuracyOptions& o, const metrics::SourceInfo& info, metrics::CornerMode mode,
                    const metrics::PipelineConfig& cfg, std::ostream* slices_out, std::ostream* flow_out) {
  const auto t0 = std::chrono::steady_clock::now();
  metrics::FlowRun run(mode, cfg, {o.outlier_px, o.outlier_fraction});
  run.score_from_us(o.score_from_us);
  run.use_imu(info.imu.get());
  SliceSummary summary;
  attach_outputs(run, metrics::to_string(mode), summary, slices_out, flow_out);
  metrics::score_reference(o.src, info, run);
  ModeResult res = finish(run, metrics::to_string(mode), summary, t0);
  res.extra["corners"] = run.corners();
  return res;
}

// What a camera delivered: "rows" (the timed run) or "host" (the host's file).
ModeResult run_delivered(const AccuracyOptions& o, const metrics::SourceInfo& info, const std::string& kind,
                         std::ostream* slices_out, std::ostream* flow_out) {
  const auto t0 = std::chrono::steady_clock::now();
  metrics::DeliveredFlow run({o.outlier_px, o.outlier_fraction});
  run.score_from_us(o.score_from_us);
  run.use_imu(info.imu.get());
  SliceSummary summary;
  attach_outputs(run, kind, summary, slices_out, flow_out);
  if (kind == "rows") metrics::score_rows(o.src, info, o.rows, run);
  else metrics::score_host(o.src, info, o.host, run);
  ModeResult res = finish(run, kind, summary, t0);
  res.processed_known = run.corners_known();
  res.extra["delivered_events"] = run.delivered_events();
  res.extra["lost_events"] = run.lost_events();
  return res;
}

// A figure, or n/a when it has no basis.
std::string fig(bool has, double v, int digits = 2) { return has ? fmt::format("{:.{}f}", v, digits) : "n/a"; }

std::string markdown_row(const std::string& label, const metrics::AccuracyReport& a, const ModeResult& r) {
  const auto& s = r.slices;
  const bool has = s.value("count", 0) > 0, gt = a.evaluated > 0;
  return fmt::format(
      "| {} | {} | {} | {:.2f} | [{:.2f}, {:.2f}] ± [{:.2f}, {:.2f}] | {} | {} | {} | {} | {} | {} | {} | {} "
      "| {} | {} |\n",
      label, a.events, fig(r.processed_known, a.processed_pct), a.density_pct, a.flow_x.mean, a.flow_y.mean,
      a.flow_x.std, a.flow_y.std, gt ? fmt::format("[{:.2f}, {:.2f}]", a.gt_x.mean, a.gt_y.mean) : "n/a",
      fig(gt, a.global_flow_error_pct),
      gt ? fmt::format("{:.2f} ± {:.2f}", a.aee_pps.mean, a.aee_pps.std) : "n/a", fig(gt, a.aee_px.mean, 3),
      fig(gt, a.aae_deg.mean), fig(gt, a.outlier_pct), s.value("count", 0),
      has ? fmt::format("{:.0f}", s["duration_us"]["mean"].get<double>()) : "-",
      // k is 0 when the source does not carry it (a camera's delivered words)
      has && s["k"]["max"].get<int>() > 0 ? fmt::format("{}-{}", s["k"]["first"].get<int>(), s["k"]["last"].get<int>())
                                          : "-",
      has ? fmt::format("{:.2f}", s["mean_distance_px"]["second_half"].get<double>()) : "-");
}

std::string markdown(const AccuracyOptions& o, const std::vector<ModeResult>& rs) {
  std::string md = fmt::format(
      "| {} | events | processed % | density % | global flow (px/s) | GT (px/s) | GF err % | AEE (px/s) "
      "| AEE (px) | AAE (deg) | outliers % | slices | exposure mean (us) | k first-last | d_avg 2nd half (px) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      o.label.empty() ? "mode" : o.label);
  for (const auto& r : rs) md += markdown_row(r.label, r.acc, r);
  // The IMU truth at each event's own time, named as such (not DVSFLOW16's).
  for (const auto& r : rs)
    if (r.instantaneous) md += markdown_row(r.label + " (instantaneous GT)", *r.instantaneous, r);
  return md;
}

nlohmann::json report_json(const metrics::AccuracyReport& a, bool processed_known) {
  nlohmann::json j = metrics::to_json(a);
  if (!processed_known) j["processed_pct"] = nullptr, j["processed"] = nullptr;
  return j;
}

void print_line(const ModeResult& r) {
  const auto& a = r.acc;
  std::cout << fmt::format("{:6}: {} events, {} % processed, density {:.2f} %, global flow [{:.2f}, {:.2f}] px/s",
                           r.label, a.events, fig(r.processed_known, a.processed_pct), a.density_pct, a.flow_x.mean,
                           a.flow_y.mean);
  if (a.evaluated)
    std::cout << fmt::format(" (GT [{:.2f}, {:.2f}], error {:.2f} %), AEE {:.2f} px/s = {:.3f} px, AAE {:.2f} deg, "
                             "outliers {:.2f} %",
                             a.gt_x.mean, a.gt_y.mean, a.global_flow_error_pct, a.aee_pps.mean, a.aee_px.mean,
                             a.aae_deg.mean, a.outlier_pct);
  else
    std::cout << " (no ground truth: GT, AEE, AAE, outliers n/a)";
  std::cout << fmt::format(", {} slices, {:.1f} s\n", r.slices.value("count", 0), r.wall_s);
}

nlohmann::json imu_json(const metrics::SourceInfo& info) {
  if (!info.imu) return nullptr;
  const auto& k = info.imu->intrinsics();
  const auto& b = info.imu->bias_dps();
  return {{"samples", info.imu_samples},
          {"span_us", {info.imu->first_us(), info.imu->last_us()}},
          {"intrinsics_px", {{"f", k.f_px}, {"cx", k.cx}, {"cy", k.cy}}},
          {"bias_dps", {b[0], b[1], b[2]}},
          {"parameters", metrics::describe(info.camera)},
          {"convention", "AEE/AAE/outliers against the truth averaged over each vector's slice interval "
                         "(DVSFLOW16); 'instantaneous' against the truth at the event's time"}};
}

// Streamed while the modes run, put in place once all have (atomic outputs).
// (OutputFile cannot move: the optional is filled in place.)
void open_csv(std::optional<output::OutputFile>& f, const std::string& path, const char* header) {
  if (path.empty()) return;
  f.emplace(path);
  f->ostream() << header;
}

int run_accuracy(AccuracyOptions& o) {
  metrics::PipelineConfig cfg = metrics::pipeline_config(o.variant);
  for (const auto& s : o.sets) {
    if (s.rfind("imu.", 0) == 0) o.src.imu_sets.push_back(s);
    else metrics::set_parameter(cfg, s);
  }
  if (!o.chip.empty()) o.src.reader.chip = o.chip;
  if (o.width) o.src.reader.width = o.width;
  if (o.height) o.src.reader.height = o.height;
  o.src.relative_time = o.time == "first-event";
  output::PathCheck()
      .input(o.src.input, "--input").input(o.src.gt == "imu" ? "" : o.src.gt, "--gt")
      .input(o.rows, "--rows").input(o.host, "--host")
      .output(o.json, "--json").output(o.csv, "--csv").output(o.markdown, "--markdown")
      .output(o.slices_csv, "--slices-csv").output(o.flow_csv, "--flow-csv")
      .check();
  const metrics::SourceInfo info = metrics::inspect_source(o.src, !o.host.empty());
  std::optional<output::OutputFile> slices, flows;
  open_csv(slices, o.slices_csv, "mode,slice,first_us,last_us,duration_us,events,k,feedback_k,vectors,"
                                 "mean_distance_px,gt_speed_pps,flow_speed_pps\n");
  open_csv(flows, o.flow_csv, "mode,t_us,x,y,p,corner,vx_pps,vy_pps,gt_vx_pps,gt_vy_pps,interval_us\n");
  std::ostream* slices_out = slices ? &slices->ostream() : nullptr;
  std::ostream* flows_out = flows ? &flows->ostream() : nullptr;
  std::vector<ModeResult> results;
  if (!o.rows.empty()) results.push_back(run_delivered(o, info, "rows", slices_out, flows_out));
  if (!o.host.empty()) results.push_back(run_delivered(o, info, "host", slices_out, flows_out));
  if (o.rows.empty() && o.host.empty())
    for (const auto& m : o.modes)
      results.push_back(run_mode(o, info, metrics::parse_corner_mode(m), cfg, slices_out, flows_out));
  nlohmann::json j = {{"schema_version", 1},        {"command", "accuracy"},   {"input", o.src.input},
                      {"ground_truth", o.src.gt},   {"variant", o.variant},    {"signal_only", o.src.signal_only},
                      {"score_from_us", o.score_from_us}, {"time_base", o.time},
                      {"parameters", metrics::describe(cfg)}, {"imu", imu_json(info)},
                      {"outlier_rule", {{"px", o.outlier_px}, {"fraction_of_gt", o.outlier_fraction}}}};
  std::string csv = metrics::csv_header() + ",corners,slices,wall_s\n";
  for (const auto& r : results) {
    nlohmann::json run = {{"mode", r.label}, {"accuracy", report_json(r.acc, r.processed_known)},
                          {"slices", r.slices}, {"wall_s", r.wall_s}};
    run.update(r.extra);
    if (r.instantaneous) run["accuracy_instantaneous_gt"] = report_json(*r.instantaneous, r.processed_known);
    j["runs"].push_back(run);
    csv += metrics::csv_row(r.label, r.acc) + fmt::format(",{},{},{:.2f}\n", r.extra.value("corners", uint64_t{0}),
                                                          r.slices.value("count", 0), r.wall_s);
    print_line(r);
  }
  if (slices) slices->commit();
  if (flows) flows->commit();
  auto write = [](const std::string& path, const std::string& text) {
    if (!path.empty()) output::write_file(path, text);
  };
  write(o.json, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  write(o.csv, csv);
  write(o.markdown, markdown(o, results));
  return 0;
}

RegisterCommand reg_accuracy{
    "accuracy", "optical-flow accuracy of ABMOF (dense, SFAST or EFAST corners) against ground truth",
    [](CLI::App& app) {
      auto o = std::make_shared<AccuracyOptions>();
      app.add_option("--input", o->src.input, "events file (any format io/ reads)")->required()->check(CLI::ExistingFile);
      app.add_option("--gt", o->src.gt,
                     "ground truth: a per-event file (edflow-vp synth's NAME.gt.csv), or 'imu' for the "
                     "rotational flow from the gyro (docs/accuracy.md); without it only density and global "
                     "flow are reported");
      app.add_option("--imu", o->src.imu_csv, "--gt imu: the gyro from this IMU CSV (convert --imu-csv) "
                                              "instead of the input's IMU stream")
          ->check(CLI::ExistingFile);
      app.add_option("--rows", o->rows, "score the timed run's per-event rows (run --rows on --input) "
                                        "instead of the reference; events without a row were lost")
          ->check(CLI::ExistingFile);
      app.add_option("--host", o->host, "score what the host received (run --host-flow on --input)")
          ->check(CLI::ExistingFile);
      app.add_option("--time", o->time, "time base: file (timestamps as read) or first-event (relative to the "
                                        "first event, as golden and run replay them)")
          ->check(CLI::IsMember({"file", "first-event"}));
      app.add_option("--mode", o->modes, "dense, sfast, efast (comma-separated for several runs)")
          ->delimiter(',');
      app.add_option("--variant", o->variant, "as-built (HLS sources, default) or thesis (§6.3-6.4)");
      app.add_option("--set", o->sets, "override a parameter, name=value (e.g. feedback.closed_loop=true, "
                                       "imu.lens_mm=6)");
      app.add_option("--chip", o->chip, "AEDAT 2.0: jAER chip, e.g. DAVIS346 (overrides # AEChip:)");
      app.add_option("--width", o->width, "input sensor width (overrides the file)");
      app.add_option("--height", o->height, "input sensor height (overrides the file)");
      app.add_option("--imu-gyro-fs", o->src.reader.imu_full_scale.gyro_dps,
                     "AEDAT 2.0: the gyro's full scale, deg/s (250, 500, 1000 = jAER's default, 2000)")
          ->check(CLI::IsMember({250.0, 500.0, 1000.0, 2000.0}));
      app.add_flag("--signal-only", o->src.signal_only, "evaluate only events the scene's motion caused");
      app.add_option("--outlier-px", o->outlier_px, "outlier limit in px (KITTI: 3)");
      app.add_option("--outlier-fraction", o->outlier_fraction, "outlier limit as a fraction of |GT| (KITTI: 0.05)");
      app.add_option("--score-from-us", o->score_from_us,
                     "score only events from this time on (earlier ones still fill the slices)");
      app.add_option("--json", o->json, "JSON report (schema_version 1)");
      app.add_option("--csv", o->csv, "CSV, one row per mode");
      app.add_option("--slices-csv", o->slices_csv, "CSV, one row per slice (k, exposure, d_avg)");
      app.add_option("--flow-csv", o->flow_csv, "CSV, one row per valid flow vector (estimate, truth)");
      app.add_option("--markdown", o->markdown, "Markdown table, one row per mode");
      app.add_option("--label", o->label, "first column's header in the Markdown table");
      return [o] { return run_accuracy(*o); };
    }};

}  // namespace
}  // namespace edflow::app
