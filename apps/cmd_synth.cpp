// edflow-vp synth SCENE.toml -o out.aedat|out.txt|out.csv: renders a
// synthetic scene through the DVS emulator and writes the events plus their
// per-event ground truth (out.gt.csv) beside them, streaming, so any scene
// length runs in constant memory.
#include <chrono>
#include <iostream>

#include <fmt/format.h>

#include "apps/command.h"
#include "common/output_guard.h"
#include "io/event_stream.h"
#include "io/imu_csv.h"
#include "synth/camera_rotation_scene.h"
#include "synth/scene_spec.h"

namespace edflow::app {
namespace {

struct SynthOptions {
  std::string scene;
  std::string output;
  std::string gt;
  std::string format;
  std::optional<uint64_t> seed;
  std::optional<double> duration_s;
};

int run_synth(const SynthOptions& o) {
  synth::SceneSpec spec = synth::load_scene_spec(o.scene);
  if (o.seed) spec.dvs.seed = *o.seed;
  if (o.duration_s) {
    // Re-load with the duration replaced would need the TOML again; scenes
    // take their duration at construction, so the override goes through it.
    TomlFile f = TomlFile::parse(o.scene);
    if (auto* scene = f.root["scene"].as_table()) scene->insert_or_assign("duration_s", *o.duration_s);
    spec = synth::parse_scene_spec(f);
    if (o.seed) spec.dvs.seed = *o.seed;
  }
  io::StreamInfo info;
  info.width = static_cast<uint16_t>(spec.scene->size().width);
  info.height = static_cast<uint16_t>(spec.scene->size().height);
  info.source = o.scene;
  info.chip = "DAVIS346";
  const io::Format fmt_ = o.format.empty() ? io::Format::Unknown : io::parse_format(o.format);
  const std::string gt_path = o.gt.empty() ? synth::ground_truth_path_for(o.output) : o.gt;
  output::PathCheck().input(o.scene, "scene").output(o.output, "--output").output(gt_path, "--gt").check();
  auto writer = io::open_writer(o.output, info, fmt_);
  synth::GroundTruthWriter gt(gt_path);
  std::vector<Event> batch;
  const auto t0 = std::chrono::steady_clock::now();
  const synth::EmulatorStats st =
      synth::emulate(*spec.scene, spec.dvs, [&](std::span<const synth::SynthEvent> events) {
        batch.clear();
        for (const auto& e : events) batch.push_back(e.ev);
        writer->write(batch);
        gt.write(events);
      });
  writer->close();
  gt.close();
  // A rotating camera also has its gyro: NAME.imu.csv, for accuracy --gt imu --imu.
  std::string imu_path;
  if (const auto* rot = dynamic_cast<const synth::CameraRotationScene*>(spec.scene.get())) {
    imu_path = o.output.substr(0, o.output.find_last_of('.')) + ".imu.csv";
    io::ImuCsvWriter imu(imu_path);
    imu.write(rot->gyro_trace(1000));
    imu.close();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const uint64_t total = st.signal_events + st.noise_events + st.hot_pixel_events;
  std::cout << fmt::format(
      "{}: {} events ({} scene, {} noise, {} hot pixel; {} lost to the refractory period) "
      "over {:.3f} s in {} frames, {:.1f} s wall\n  events: {}\n  ground truth: {}\n",
      spec.name, total, st.signal_events, st.noise_events, st.hot_pixel_events,
      st.refractory_suppressed, spec.scene->duration_s(), st.frames, wall, o.output, gt_path);
  if (!imu_path.empty()) std::cout << fmt::format("  gyro (1 kHz): {}\n", imu_path);
  return 0;
}

RegisterCommand reg_synth{
    "synth", "render a synthetic scene (TOML spec) to DVS events plus per-event ground-truth flow",
    [](CLI::App& app) {
      auto o = std::make_shared<SynthOptions>();
      app.add_option("scene", o->scene, "scene spec, e.g. scenarios/synth/slider_like.toml")
          ->required()
          ->check(CLI::ExistingFile);
      app.add_option("-o,--output", o->output, "events file (.aedat, .txt or .csv)")->required();
      app.add_option("--gt", o->gt, "ground-truth CSV (default: beside the output, NAME.gt.csv)");
      app.add_option("--format", o->format, "event format if not from the file name (aedat2, txt, csv)");
      app.add_option("--seed", o->seed, "override the spec's [dvs] seed");
      app.add_option("--duration", o->duration_s, "override the scene's duration_s (seconds)")
          ->check(CLI::PositiveNumber);
      return [o] { return run_synth(*o); };
    }};

}  // namespace
}  // namespace edflow::app
