// `edflow-vp golden --input FILE [--out rows.csv] [--set name=value]...`:
// runs a recording through the untimed as-built pipeline (SFAST then ABMOF,
// reference/; --set changes its parameters) and writes one row per input
// event in the golden files' layout
// `i,sfast_corner,abmof_word,rotation,valid,ofx,ofy`, so it can be diffed
// against ../shared/golden/*.hls.csv.gz; prints the final status registers,
// the findings and the effective configuration (text, or JSON with --json).
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/command.h"
#include "common/output_file.h"
#include "common/output_guard.h"
#include "sim/report.h"

#if __has_include("io/event_stream.h") && __has_include("platforms/davis346zynq/camera_params.h")
#include "io/event_stream.h"
#include "reference/edflow_reference.h"
#include "reference/golden_row.h"
#include "reference/slice_geometry.h"
#include "platforms/davis346zynq/camera_params.h"
#include "platforms/davis346zynq/edflow/described_status.h"
#include "platforms/davis346zynq/register_map.h"

namespace {

using namespace edflow::ref;
using nlohmann::json;

struct GoldenArgs {
  std::string input, out, variant = "as-built", chip;
  uint16_t width = 0, height = 0;  // the reader's sensor size (a file without one)
  uint32_t sfast_register = 0, abmof_register = 0;
  bool json = false;
  bool keep_time = false;  // do not rebase timestamps to the first event
  bool allow_short = false;  // an input with no event, or fewer than declared, is fine
  std::string sensor;      // WxH the IPs are built for (default the DAVIS346)
  std::string config;      // TOML file of parameters, as `run -c`
  std::vector<std::string> sets;  // name=value of the camera's tree, as `run --set`
};

struct Totals {
  uint64_t events = 0, corners = 0, rotations = 0, valid = 0, no_flow = 0, matched = 0;
  uint64_t sad_ops = 0, words_read = 0, words_cleared = 0;
};

void add(Totals& t, const EdflowRow& r) {
  t.events++;
  t.corners += r.sfast.corner;
  if (!r.abmof_ran) return;
  t.rotations += r.abmof.rotation;
  t.valid += r.abmof.valid;
  t.no_flow += r.abmof.word == kWordNoFlow;
  t.matched += r.abmof.work.matched;
  for (const ScaleWork& w : r.abmof.work.scale) {
    t.sad_ops += w.sad_ops;
    t.words_read += w.words_read;
    t.words_cleared += w.words_cleared;
  }
}

json report(const GoldenArgs& a, const json& tree, const EdflowReference& ref, const Totals& t) {
  const SfastStatus& s = ref.sfast().status();
  AbmofStatus b = ref.abmof().status();
  json findings = json::array();
  for (const auto& f : ref.findings().findings())
    findings.push_back({{"code", f.code}, {"place", f.place}, {"message", f.message}, {"t_us", f.t_us},
                        {"event_index", f.event_index}, {"occurrences", f.occurrences}});
  return {{"schema_version", 1},
          {"input", a.input},
          {"variant", a.variant},
          {"counts", {{"events", t.events}, {"corners", t.corners}, {"rotations", t.rotations},
                      {"valid_vectors", t.valid}, {"no_flow", t.no_flow}, {"matched_events", t.matched}}},
          {"work", {{"sad_ops", t.sad_ops}, {"bram_words_read", t.words_read}, {"bram_words_cleared", t.words_cleared}}},
          {"status",
           {{edflow::davis::sfast_block().name, edflow::davis::described_status(edflow::davis::sfast_block(), s)},
            {edflow::davis::abmof_block().name, edflow::davis::described_status(edflow::davis::abmof_block(), b)}}},
          {"findings", findings},
          {"config", tree},
          {"registers", {{"sfast_config", a.sfast_register}, {"abmof_config", a.abmof_register}}}};
}

void print_text(const json& j) {
  const auto& c = j["counts"];
  fmt::print("input:     {} ({})\n", j["input"].get<std::string>(), j["variant"].get<std::string>());
  fmt::print("events:    {}, corners {}, rotations {}, valid vectors {}, no flow {}\n", c["events"].get<uint64_t>(),
             c["corners"].get<uint64_t>(), c["rotations"].get<uint64_t>(), c["valid_vectors"].get<uint64_t>(),
             c["no_flow"].get<uint64_t>());
  const auto& s = j["status"]["sfast"];
  fmt::print("SFAST:     events in {} / events out {} / corners {}; threshold {}, area threshold {}\n",
             s["events_in"].get<uint64_t>(), s["events_out"].get<uint64_t>(), s["corners"].get<uint64_t>(),
             s["threshold"].get<uint32_t>(), s["area_threshold"].get<uint32_t>());
  const auto& b = j["status"]["abmof"];
  fmt::print("ABMOF:     delta-ts {}, area threshold {}, feedback threshold {}, vector count {}, radius sum {}, "
             "average target {}\n",
             b["delta_ts"].get<uint32_t>(), b["area_threshold"].get<uint32_t>(),
             b["feedback_threshold"].get<uint32_t>(), b["vector_count"].get<uint32_t>(),
             b["radius_sum"].get<uint32_t>(), b["average_target"].get<uint32_t>());
  for (const auto& f : j["findings"])
    fmt::print("finding:   {} at event {} (t {} us), {} times: {}\n", f["code"].get<std::string>(),
               f["event_index"].get<int64_t>(), f["t_us"].get<int64_t>(), f["occurrences"].get<uint64_t>(),
               f["message"].get<std::string>());
}

int run(const GoldenArgs& a) {
  // The camera's whole tree, filled as `run` fills it, so a what-if (e.g.
  // abmof.scales=2) compares with the timed camera; the untimed blocks
  // take its functional part (timing parameters change nothing here).
  edflow::davis::PlatformConfig camera;
  edflow::ParamTree tree;
  edflow::davis::configure(camera, tree, {a.variant, a.config, a.sensor, a.sets});
  EdflowConfig cfg{camera.edflow.sfast, camera.edflow.abmof, a.sfast_register, a.abmof_register};
  edflow::io::ReaderOptions ropts;
  if (!a.chip.empty()) ropts.chip = a.chip;
  if (a.width) ropts.width = a.width;
  if (a.height) ropts.height = a.height;
  edflow::output::PathCheck().input(a.input, "--input").input(a.config, "--config").output(a.out, "--out").check();
  auto reader = edflow::io::open_reader(a.input, ropts);
  std::optional<edflow::output::OutputFile> out;  // in place once every row is written
  if (!a.out.empty()) {
    out.emplace(a.out);
    out->write(std::string_view(edflow::ref::kGoldenRowHeader));
  }
  auto ref = std::make_unique<EdflowReference>(cfg);
  Totals t;
  std::vector<edflow::Event> batch(8192);
  bool first = true;
  int64_t t0 = 0;
  while (size_t n = reader->read(batch)) {
    for (size_t i = 0; i < n; ++i) {
      // The golden convention: t relative to the first event (which has t = 0,
      // so it is never a corner), as the IPs see a freshly reset camera.
      if (first && !a.keep_time) t0 = batch[i].t_us;
      first = false;
      batch[i].t_us -= t0;
      EdflowRow r = ref->process(batch[i]);
      add(t, r);
      if (out) edflow::ref::write_golden_row(out->stream(), r.index, r.sfast.corner, r.abmof_ran ? &r.abmof : nullptr);
    }
  }
  if (out) out->commit();
  json j = report(a, tree.effective(), *ref, t);
  if (a.json) std::cout << edflow::sim::dump_json(j) << "\n";
  else print_text(j);
  if (std::string why = edflow::io::short_input(*reader); !why.empty()) {
    std::cerr << "edflow-vp golden: " << (a.allow_short ? "warning: " : "error: ") << why
              << (a.allow_short ? "\n" : " (--allow-short accepts it)\n");
    if (!a.allow_short) return 1;
  }
  return 0;
}

const edflow::app::RegisterCommand reg{
    "golden", "Run a recording through the untimed as-built SFAST+ABMOF; one golden-layout row per event",
    [](CLI::App& sub) {
      auto a = std::make_shared<GoldenArgs>();
      sub.add_option("--input", a->input, "event file (any readable format, e.g. the golden *.events.csv.gz)")
          ->required();
      sub.add_option("--out", a->out, "write the rows i,sfast_corner,abmof_word,rotation,valid,ofx,ofy here");
      sub.add_option("--variant", a->variant, "as-built (default) or thesis")
          ->check(CLI::IsMember({"as-built", "thesis"}));
      sub.add_option("--sfast-config", a->sfast_register, "SFAST config register 0x10 (default 0)");
      sub.add_option("--abmof-config", a->abmof_register, "ABMOF config register 0x10 (default 0)");
      sub.add_flag("--json", a->json, "print the report as JSON instead of text");
      sub.add_option("--chip", a->chip, "AEDAT 2.0: jAER chip, e.g. DAVIS346 (overrides # AEChip:)");
      sub.add_option("--width", a->width, "input sensor width (overrides the file)");
      sub.add_option("--height", a->height, "input sensor height (overrides the file)");
      sub.add_option("--sensor", a->sensor, "WxH: build the IPs for this sensor (as `run --sensor`)");
      sub.add_option("--config,-c", a->config, "TOML file of parameters (as `run -c`)");
      sub.add_option("--set", a->sets,
                     "name=value: a parameter by its `run` name (e.g. abmof.scales=2; `edflow-vp params` "
                     "lists them); repeatable");
      sub.add_flag("--keep-time", a->keep_time,
                   "use the file's timestamps as they are (default: relative to the first event, as "
                   "the golden files)");
      sub.add_flag("--allow-short", a->allow_short,
                   "exit 0 for an input with no event, or fewer than it declares (default: exit 1)");
      return [a] { return run(*a); };
    }};

}  // namespace
#endif  // io and reference present
