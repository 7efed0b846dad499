// edflow-vp resources: the resource estimate (LUT, FF, BRAM18K, DSP48) of the
// EDFLOW design beside Table 6.5, and its power at the quiet and busy
// operating points beside Fig. 6.20, for the parameters given (--set).
// --calibrate fits the profile's factors; --markdown prints the tables of
// docs/power.md.
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/command.h"
#include "models/memory/efast_sae_memory.h"
#include "platforms/davis346zynq/edflow/edflow_ip.h"
#include "power/calibrate.h"
#include "power/estimator.h"
#include "power/operating_point.h"
#include "power/reference_timeline.h"
#include "io/event_stream.h"
#include "power/thesis_figures.h"
#include "platforms/davis346zynq/camera_params.h"
#include "power/design_config.h"

namespace {

using namespace edflow::power;

struct Options {
  std::vector<std::string> assignments;
  std::string config, variant = "as-built", sensor;
  std::string profile = "xc7z100-1";
  std::string clock_text;    // --clock-mhz: one more --set clock_mhz=
  double clock_mhz = 100.0;  // the tree's clock_mhz
  bool calibrate = false, markdown = false, json = false;
  std::string timeline;  // recording for the untimed power-over-time CSV
  double window_us = 1000;
};

// Power per window of event time from the untimed reference run, as CSV.
int timeline(const Options& o, const DesignConfig& cfg, const TechProfile& profile) {
  auto reader = edflow::io::open_reader(o.timeline);
  ReferenceTimeline tl(cfg, profile, o.window_us, o.clock_mhz);
  std::vector<edflow::Event> buf(4096);
  while (size_t n = reader->read(buf))
    for (size_t i = 0; i < n; ++i) tl.feed(buf[i]);
  tl.finish();
  std::cout << tl.series().csv();
  return 0;
}

std::string pct(double est, double ref) {
  return ref > 0 ? fmt::format("{:+.1f} %", 100.0 * (est - ref) / ref) : "-";
}

void print_resources(const ResourceTable& t, bool md) {
  const char* head = md ? "| module | LUT | LUT (thesis) | FF | FF (thesis) | BRAM18K | BRAM18K (thesis) | DSP48 | DSP48 (thesis) |\n|---|---|---|---|---|---|---|---|---|\n"
                        : "module                        LUT   thesis       FF   thesis  BRAM18K thesis   DSP thesis\n";
  std::cout << head;
  auto line = [&](const std::string& m, const Resources& r, const thesis::ResourceFigure* f) {
    if (md)
      std::cout << fmt::format("| {} | {:.0f} | {} | {:.0f} | {} | {} | {} | {} | {} |\n", m, r.lut,
                               f ? fmt::format("{:.0f} ({})", f->lut, pct(r.lut, f->lut)) : "",
                               r.ff, f ? fmt::format("{:.0f} ({})", f->ff, pct(r.ff, f->ff)) : "",
                               r.bram18k, f ? std::to_string(f->bram18k) : "", r.dsp,
                               f ? std::to_string(f->dsp) : "");
    else
      std::cout << fmt::format("{:<26} {:>7.0f} {:>8} {:>8.0f} {:>8} {:>8} {:>6} {:>5} {:>6}\n", m,
                               r.lut, f ? fmt::format("{:.0f}", f->lut) : "", r.ff,
                               f ? fmt::format("{:.0f}", f->ff) : "", r.bram18k,
                               f ? std::to_string(f->bram18k) : "", r.dsp, f ? std::to_string(f->dsp) : "");
  };
  for (auto& row : t.rows) {
    const thesis::ResourceFigure* f = nullptr;
    for (auto& x : thesis::kTable65)
      if (row.module == x.module) f = &x;
    line(row.module, row.r, f);
  }
  line("total", t.total(), &thesis::kTable65Total);
}

// The parts no public figure prices (resources.h), said rather than left at 0.
void print_unmodelled(bool md) {
  for (const auto& p : edflow::power::unmodelled_parts())
    std::cout << fmt::format("{}not modelled, {}: {}{}\n", md ? "\n" : "", p.part, p.note, md ? "." : "");
}

void print_power(const PowerEstimate& busy, const PowerEstimate& quiet, bool md) {
  std::cout << (md ? "\n| figure | busy (10 Meps, 10 % corners) | quiet (no events) | thesis (Fig. 6.20) |\n|---|---|---|---|\n"
                   : "\npower (W)                      busy    quiet   thesis\n");
  auto line = [&](const char* what, double b, double q, const std::string& ref) {
    std::cout << (md ? fmt::format("| {} | {:.3f} | {:.3f} | {} |\n", what, b, q, ref)
                     : fmt::format("{:<28} {:>7.3f} {:>8.3f} {:>8}\n", what, b, q, ref));
  };
  line("total on-chip dynamic", busy.total_dynamic_w, quiet.total_dynamic_w, "2.96");
  line("EDFLOW IP (SFAST + ABMOF)", busy.edflow_dynamic_w, quiet.edflow_dynamic_w, "1.03");
  line("activity-proportional part", busy.activity_w, quiet.activity_w, "~0.40 swing");
  for (const char* m : {"aer", "sfast", "abmof", "abmof.rw_slices", "abmof.col_sad",
                        "abmof.row_summer", "abmof.find_stream_min", "abmof.streams", "abmof.control",
                        "sfast.rw_sae", "usb"})
    line(m, busy.at(m).dynamic_w(), quiet.at(m).dynamic_w(), "");
  line("PS7 + clocking + other PL (fixed)", busy.fixed_w, quiet.fixed_w, "");
  line("device static (not in Fig. 6.20)", busy.device_static_w, quiet.device_static_w, "");
  std::cout << (md ? fmt::format("\nEDFLOW energy at the busy point: {:.1f} nJ per input event, {:.1f} nJ per matched event.\n",
                                 busy.energy_per_event_j * 1e9, busy.energy_per_flow_vector_j * 1e9) +
                         fmt::format("Activity part alone: {:.2f} nJ per input event.\n", busy.activity_energy_per_event_j * 1e9)
                   : fmt::format("EDFLOW energy (busy): {:.1f} nJ/event, {:.1f} nJ/matched event\n",
                                 busy.energy_per_event_j * 1e9, busy.energy_per_flow_vector_j * 1e9));
}

// EFAST's timestamp surface (chapter 4): not part of the design above (the
// camera runs SFAST); what edflow.corner_detector = efast would add.
void print_efast_sae(const edflow::memory::BankedArray& sae, bool md) {
  std::cout << fmt::format(
      "{}EFAST timestamp surface (edflow.corner_detector=efast, in place of SFAST): {} RAMs x {} words "
      "x {} bit -> {} BRAM18K ({:.1f} % used); for the as-built layout the HLS report of EFAST_process_data says 456{}\n",
      md ? "\n" : "", sae.banks(), sae.bank_depth(), sae.word_bits(), sae.bram18k(),
      100 * edflow::memory::efast_sae_utilisation(sae), md ? "." : "");
}

int run(Options o) {
  // The camera's whole tree, as `run` fills it; the estimate is a function
  // of it (power/design_config.h), what-ifs of the estimate alone included.
  edflow::davis::PlatformConfig camera;
  edflow::ParamTree tree;
  edflow::davis::ParamSources src{o.variant, o.config, o.sensor, o.assignments};
  src.simulated = false;
  if (!o.clock_text.empty()) src.assignments.push_back("clock_mhz=" + o.clock_text);
  edflow::davis::configure(camera, tree, src);
  const DesignConfig cfg = design_from(camera);
  const auto& efast_layout = camera.edflow.efast_sae;
  o.clock_mhz = camera.kernel.clock_mhz;
  const TechProfile profile = load_profile(profile_path(o.profile));
  if (o.calibrate) {
    const auto fit = fit_calibration(profile, cfg, o.clock_mhz);
    const auto& c = fit.factors;
    std::cout << fmt::format(
        "[calibration]\nactivity = {:.4f}\nidle = {:.4f}\nfixed = {:.4f}\nlut_abmof = {:.4f}\n"
        "ff_abmof = {:.4f}\nlut_sfast = {:.4f}\nff_sfast = {:.4f}\n# furthest from 1: {}; all in "
        "[0.5, 2]: {}\n",
        c.activity, c.idle, c.fixed, c.lut_abmof, c.ff_abmof, c.lut_sfast, c.ff_sfast, fit.worst,
        fit.all_in_range ? "yes" : "NO (the model is wrong)");
    return fit.all_in_range ? 0 : 1;
  }
  if (!o.timeline.empty()) return timeline(o, cfg, profile);
  const auto res = estimate_resources(cfg, profile.calibration);
  const auto efast_sae = edflow::memory::efast_sae_array(efast_layout);
  const auto busy = estimate_power(profile, res, operating_activity(cfg, busy_point()), o.clock_mhz);
  const auto quiet = estimate_power(profile, res, operating_activity(cfg, quiet_point()), o.clock_mhz);
  if (o.json) {
    std::cout << nlohmann::json{{"resources", res.to_json()}, {"busy", busy.to_json()},
                                {"quiet", quiet.to_json()}, {"profile", profile.to_json()},
                                {"efast_sae", edflow::davis::efast_sae_json(efast_layout)},
                                {"unmodelled", edflow::power::unmodelled_json(true)},
                                {"config", tree.effective()}}
                     .dump(2)
              << "\n";
    return 0;
  }
  if (!o.markdown) std::cout << "profile " << profile.name << ", clock " << o.clock_mhz << " MHz\n";
  print_resources(res, o.markdown);
  print_efast_sae(efast_sae, o.markdown);
  print_unmodelled(o.markdown);
  print_power(busy, quiet, o.markdown);
  return 0;
}

std::function<int()> setup(CLI::App& sub) {
  auto o = std::make_shared<Options>();
  sub.add_option("--set", o->assignments,
                 "parameter name=value, the names `run --set` takes (repeatable; `edflow-vp params` lists "
                 "them, hardware: estimated / estimate_only ones change the estimate)");
  sub.add_option("--config,-c", o->config, "TOML file of parameters (as `run -c`)");
  sub.add_option("--variant", o->variant, "starting point: as-built (default) or thesis (scenarios/variants/)");
  sub.add_option("--sensor", o->sensor, "WxH: the IPs built for this sensor (as `run --sensor`)");
  sub.add_option("--profile", o->profile, "technology profile: a name in power/profiles or a path");
  sub.add_option("--clock-mhz", o->clock_text, "PL clock, MHz (shorthand for --set clock_mhz=...)");
  sub.add_flag("--calibrate", o->calibrate, "fit the profile's calibration factors to the thesis");
  sub.add_flag("--markdown", o->markdown, "print the docs/power.md tables");
  sub.add_flag("--json", o->json, "print JSON");
  sub.add_option("--timeline", o->timeline,
                 "recording: print power per window of event time as CSV (untimed reference run)");
  sub.add_option("--window-us", o->window_us, "window length for --timeline, us");
  return [o]() {
    try {
      return run(*o);
    } catch (const std::exception& e) {
      std::cerr << "edflow-vp resources: " << e.what() << "\n";
      return 2;
    }
  };
}

const edflow::app::RegisterCommand reg{"resources", "resource and power estimate vs the thesis", setup};

}  // namespace
