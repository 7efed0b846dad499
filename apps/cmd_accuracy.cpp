// edflow-vp accuracy --input EVENTS [--gt GT] --mode dense,sfast,efast:
// runs the events through ABMOF (dense, or at SFAST or EFAST corners) from
// edflow_reference and reports accuracy against the per-event ground truth
// (metrics/flow_accuracy.h): JSON, CSV, per-slice CSV, a Markdown table.
#include <chrono>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "apps/command.h"
#include "io/event_stream.h"
#include "metrics/flow_run.h"
#include "platforms/davis346zynq/camera_params.h"
#include "synth/ground_truth.h"

namespace edflow::app {
namespace {

struct AccuracyOptions {
  std::string input, gt, variant = "as-built", config, json, csv, slices_csv, flow_csv, markdown, label;
  std::vector<std::string> modes{"dense"};
  std::vector<std::string> sets;
  bool signal_only = false;
  double outlier_px = 3.0, outlier_fraction = 0.05;
  int64_t score_from_us = 0;
};

struct ModeResult {
  metrics::CornerMode mode;
  metrics::AccuracyReport acc;
  uint64_t corners = 0;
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

ModeResult run_mode(const AccuracyOptions& o, metrics::CornerMode mode, const metrics::PipelineConfig& cfg,
                    std::ofstream* slices_out, std::ofstream* flow_out) {
  ModeResult res{mode, {}, 0, {}, 0};
  auto reader = io::open_reader(o.input);
  std::unique_ptr<synth::GroundTruthReader> gt;
  if (!o.gt.empty()) gt = std::make_unique<synth::GroundTruthReader>(o.gt);
  metrics::FlowRun run(mode, cfg, {o.outlier_px, o.outlier_fraction});
  run.score_from_us(o.score_from_us);
  SliceSummary summary;
  run.on_slice = [&](const metrics::SliceRecord& s) {
    summary.all.push_back(s);
    if (slices_out)
      *slices_out << fmt::format("{},{},{},{},{},{},{},{},{},{:.4f},{:.3f},{:.3f}\n", metrics::to_string(mode),
                                 s.index, s.span.first_us, s.span.last_us, s.span.duration_us(),
                                 s.span.events, s.k, s.feedback_k, s.vectors, s.mean_distance_px,
                                 s.gt_speed_pps, s.flow_speed_pps);
  };
  if (flow_out)
    run.on_flow = [&](const metrics::FlowEvent& f) {
      *flow_out << fmt::format("{},{},{},{},{},{:d},{:.3f},{:.3f},{:.3f},{:.3f},{:.1f}\n", metrics::to_string(mode),
                               f.ev.t_us, f.ev.x, f.ev.y, int(f.ev.p), f.corner, f.sample.vx_pps, f.sample.vy_pps,
                               f.sample.gx_pps, f.sample.gy_pps, f.sample.interval_s * 1e6);
    };
  std::vector<Event> buf(65536);
  synth::SynthEvent truth;
  const auto t0 = std::chrono::steady_clock::now();
  while (size_t n = reader->read(buf)) {
    for (size_t i = 0; i < n; ++i) {
      const Event& e = buf[i];
      std::optional<synth::Velocity> v;
      if (gt) {
        if (!gt->next(truth))
          throw std::runtime_error(fmt::format("{}: ends before the events", o.gt));
        if (!(truth.ev == e))
          throw std::runtime_error(fmt::format("{}:{}: event ({}, {}, {}, {}) does not match the events file's "
                                               "({}, {}, {}, {})", o.gt, gt->line(), truth.ev.t_us, truth.ev.x,
                                               truth.ev.y, int(truth.ev.p), e.t_us, e.x, e.y, int(e.p)));
        if (!o.signal_only || truth.kind == synth::EventKind::Signal) v = synth::Velocity{truth.vx_pps, truth.vy_pps};
      }
      run.process(e, v);
    }
  }
  if (gt && gt->next(truth)) throw std::runtime_error(fmt::format("{}: longer than the events file", o.gt));
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.acc = run.report();
  res.corners = run.corners();
  res.slices = summary.to_json();
  return res;
}

std::string markdown(const AccuracyOptions& o, const std::vector<ModeResult>& rs) {
  std::string md = fmt::format(
      "| {} | events | processed % | density % | global flow (px/s) | GT (px/s) | GF err % | AEE (px/s) "
      "| AEE (px) | AAE (deg) | outliers % | slices | exposure mean (us) | k first-last | d_avg 2nd half (px) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      o.label.empty() ? "mode" : o.label);
  for (const auto& r : rs) {
    const auto& a = r.acc;
    const auto& s = r.slices;
    const bool has = s.value("count", 0) > 0;
    md += fmt::format(
        "| {} | {} | {:.2f} | {:.2f} | [{:.2f}, {:.2f}] ± [{:.2f}, {:.2f}] | [{:.2f}, {:.2f}] | {:.2f} | {:.2f} ± {:.2f} "
        "| {:.3f} | {:.2f} | {:.2f} | {} | {} | {} | {} |\n",
        metrics::to_string(r.mode), a.events, a.processed_pct, a.density_pct, a.flow_x.mean, a.flow_y.mean,
        a.flow_x.std, a.flow_y.std, a.gt_x.mean, a.gt_y.mean, a.global_flow_error_pct, a.aee_pps.mean,
        a.aee_pps.std, a.aee_px.mean, a.aae_deg.mean, a.outlier_pct, s.value("count", 0),
        has ? fmt::format("{:.0f}", s["duration_us"]["mean"].get<double>()) : "-",
        has ? fmt::format("{}-{}", s["k"]["first"].get<int>(), s["k"]["last"].get<int>()) : "-",
        has ? fmt::format("{:.2f}", s["mean_distance_px"]["second_half"].get<double>()) : "-");
  }
  return md;
}

int run_accuracy(const AccuracyOptions& o) {
  // The camera's tree, filled as `run` fills it; the blocks take its
  // functional part.
  davis::PlatformConfig camera;
  ParamTree tree;
  davis::configure(camera, tree, {o.variant, o.config, "", o.sets});
  const metrics::PipelineConfig cfg{camera.edflow.abmof, camera.edflow.sfast_ip(), camera.edflow.efast_config()};
  std::unique_ptr<std::ofstream> slices;
  if (!o.slices_csv.empty()) {
    slices = std::make_unique<std::ofstream>(o.slices_csv);
    *slices << "mode,slice,first_us,last_us,duration_us,events,k,feedback_k,vectors,mean_distance_px,"
               "gt_speed_pps,flow_speed_pps\n";
  }
  std::unique_ptr<std::ofstream> flows;
  if (!o.flow_csv.empty()) {
    flows = std::make_unique<std::ofstream>(o.flow_csv);
    *flows << "mode,t_us,x,y,p,corner,vx_pps,vy_pps,gt_vx_pps,gt_vy_pps,interval_us\n";
  }
  std::vector<ModeResult> results;
  for (const auto& m : o.modes)
    results.push_back(run_mode(o, metrics::parse_corner_mode(m), cfg, slices.get(), flows.get()));
  nlohmann::json j = {{"schema_version", 1},   {"command", "accuracy"}, {"input", o.input},
                      {"ground_truth", o.gt},  {"variant", o.variant},  {"signal_only", o.signal_only},
                      {"score_from_us", o.score_from_us},
                      {"config", tree.effective()},
                      {"outlier_rule", {{"px", o.outlier_px}, {"fraction_of_gt", o.outlier_fraction}}}};
  std::string csv = metrics::csv_header() + ",corners,slices,wall_s\n";
  for (const auto& r : results) {
    j["runs"].push_back({{"mode", metrics::to_string(r.mode)}, {"accuracy", metrics::to_json(r.acc)},
                         {"corners", r.corners}, {"slices", r.slices}, {"wall_s", r.wall_s}});
    csv += metrics::csv_row(metrics::to_string(r.mode), r.acc) +
           fmt::format(",{},{},{:.2f}\n", r.corners, r.slices.value("count", 0), r.wall_s);
    const auto& a = r.acc;
    std::cout << fmt::format("{:6}: {} events, {:.2f} % processed, density {:.2f} %, global flow [{:.2f}, {:.2f}] px/s",
                             metrics::to_string(r.mode), a.events, a.processed_pct, a.density_pct, a.flow_x.mean,
                             a.flow_y.mean);
    if (a.evaluated)
      std::cout << fmt::format(" (GT [{:.2f}, {:.2f}], error {:.2f} %), AEE {:.2f} px/s = {:.3f} px, AAE {:.2f} deg, "
                               "outliers {:.2f} %",
                               a.gt_x.mean, a.gt_y.mean, a.global_flow_error_pct, a.aee_pps.mean, a.aee_px.mean,
                               a.aae_deg.mean, a.outlier_pct);
    else
      std::cout << " (no ground truth)";
    std::cout << fmt::format(", {} slices, {:.1f} s\n", r.slices.value("count", 0), r.wall_s);
  }
  auto write = [](const std::string& path, const std::string& text) {
    std::ofstream f(path);
    f << text;
    if (!f) throw std::runtime_error(path + ": write failed");
  };
  if (!o.json.empty()) write(o.json, j.dump(2) + "\n");
  if (!o.csv.empty()) write(o.csv, csv);
  if (!o.markdown.empty()) write(o.markdown, markdown(o, results));
  return 0;
}

RegisterCommand reg_accuracy{
    "accuracy", "optical-flow accuracy of ABMOF (dense, SFAST or EFAST corners) against ground truth",
    [](CLI::App& app) {
      auto o = std::make_shared<AccuracyOptions>();
      app.add_option("--input", o->input, "events file (any format io/ reads)")->required()->check(CLI::ExistingFile);
      app.add_option("--gt", o->gt, "per-event ground truth (edflow-vp synth's NAME.gt.csv); "
                                    "without it only density and global flow are reported")
          ->check(CLI::ExistingFile);
      app.add_option("--mode", o->modes, "dense, sfast, efast (comma-separated for several runs)")
          ->delimiter(',');
      app.add_option("--variant", o->variant, "as-built (HLS sources, default) or thesis (§6.3-6.4)");
      app.add_option("--config,-c", o->config, "TOML file of parameters (as `run -c`)");
      app.add_option("--set", o->sets, "override a parameter, name=value (e.g. feedback.closed_loop=true; "
                                       "`edflow-vp params` lists them)");
      app.add_flag("--signal-only", o->signal_only, "evaluate only events the scene's motion caused");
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
