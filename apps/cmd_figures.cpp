// edflow-vp figures: the timing yardsticks of the thesis (§6.4, Table 6.4,
// §6.6) measured on the model, as built and as the thesis describes it.
// Every figure comes from a run of the virtual camera (this program runs
// itself once per scenario) and the statistics its PEs kept.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <tuple>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/command.h"
#include "platforms/davis346zynq/pe_roles.h"

namespace {

namespace fs = std::filesystem;
namespace pe_role = edflow::davis::pe_role;
using nlohmann::json;

// Saturating runs: an ideal sensor interface and USB link and FIFOs deep
// enough that nothing is dropped before the IPs, so the IPs are the
// bottleneck and every event is processed (like SD-card playback, A.5).
// What-if settings; the defaults model the real camera.
const char* kIdealIo =
    " --set aer.row_cycles=1 --set aer.col_cycles=1 --set aer.second_col_cycles=1"
    " --set aer.sensor_backlog=1048576 --set aer.dvs_fifo_depth=1048576"
    " --set usb.bandwidth_mbyte_s=100000";

json run_scenario(const std::string& args) {
  const fs::path report = fs::temp_directory_path() / fmt::format("edflow_figures_{}.json", getpid());
  const std::string cmd = fmt::format("{} run --quiet --report {} {}", fs::read_symlink("/proc/self/exe").string(),
                                      report.string(), args);
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("scenario failed: " + cmd);
  std::ifstream f(report);
  json j = json::parse(f);
  fs::remove(report);
  return j;
}

double period_ps(const json& r) { return 1e6 / r["config"]["clock_mhz"]["value"].get<double>(); }

// Cycles of a PE's own work per item (its cycle formula; no waiting).
double work_cycles(const json& r, const std::string& pe) {
  const auto& s = r["stats"][pe];
  return s["work_time"]["value"].get<double>() / period_ps(r) / s["items_in"]["value"].get<double>();
}

// The same per flow event: unmatched events pass in one cycle.
double matched_cycles(const json& r, const std::string& pe, const std::string& time = "work_time") {
  const auto& s = r["stats"][pe];
  const double items = s["items_in"]["value"].get<double>();
  const double matched = r["stats"][pe_role::abmof_input()]["selected"]["value"].get<double>();
  return (s[time]["value"].get<double>() / period_ps(r) - (items - matched)) / matched;
}

// Simulated time per event that went through the whole pipeline.
double us_per_event(const json& r) {
  return r["run"]["simulated_time_s"].get<double>() * 1e6 /
         r["stats"][pe_role::flow_output()]["items_in"]["value"].get<double>();
}

// A PE of one of ABMOF's scales (the matching PEs).
bool in_a_scale(const std::string& pe) {
  for (int s = 0; s < 3; ++s)
    if (pe.rfind(pe_role::abmof_scale(s) + ".", 0) == 0) return true;
  return false;
}

struct Row {
  std::string what, thesis;
  double as_built, thesis_variant;
  std::string unit, note;
};

std::vector<Row> measure(const std::string& stream) {
  std::vector<Row> rows;
  // No event skipping (§3.2.5), so every event of the dense run is a flow event.
  const std::string dense = " --generate random:rate_meps=40,events=20000 --set match.dense=true"
                            " --set abmof.skip_when_half_full=false" + std::string(kIdealIo);
  const std::string sparse = " --generate random:rate_meps=40,events=200000" + std::string(kIdealIo);
  json db = run_scenario(dense), dt = run_scenario(dense + " --variant thesis");
  json sb = run_scenario(sparse), st = run_scenario(sparse + " --variant thesis");
  const std::string s0 = pe_role::col_sad(0);
  rows.push_back({"ABMOF fine-scale ColSad cycles per flow event", "91 (NPC 2)", matched_cycles(db, s0),
                  matched_cycles(dt, s0), "cycles", "as built NPC 3: 63 iterations + 5 (HLS 68)"});
  double worst_b = 0, worst_t = 0;
  std::string worst_name;
  for (auto& [name, pe] : db["pes"].items())
    if (in_a_scale(name) && matched_cycles(db, name) > worst_b) {
      worst_b = matched_cycles(db, name);
      worst_name = name;
    }
  for (auto& [name, pe] : dt["pes"].items())
    if (in_a_scale(name)) worst_t = std::max(worst_t, matched_cycles(dt, name));
  rows.push_back({"ABMOF cycles per flow event (slowest PE)", "about 100 (1 us)", worst_b, worst_t, "cycles",
                  "as built: " + worst_name.substr(std::min(worst_name.size(), pe_role::edflow_ip().size() + 1))});
  rows.push_back({"dense ABMOF time per flow event (whole run)", "1 us", us_per_event(db), us_per_event(dt),
                  "us", "every event matched, saturated"});
  const double sads_b = db["stats"][s0]["sad_ops"]["value"].get<double>() +
                        db["stats"][pe_role::col_sad(1)]["sad_ops"]["value"].get<double>() +
                        db["stats"][pe_role::col_sad(2)]["sad_ops"]["value"].get<double>();
  const double matched_b = db["stats"][pe_role::abmof_input()]["selected"]["value"].get<double>();
  rows.push_back({"SADs per flow event", "41307", sads_b / matched_b, sads_b / matched_b, "ops", "b = 7/13/25, r = 3"});
  double sf_b = 0, sf_t = 0;
  for (const std::string& pe : {pe_role::sfast_pe(pe_role::kCornerFirst), pe_role::sfast_pe(pe_role::kRwSae)}) {
    sf_b = std::max(sf_b, work_cycles(sb, pe));
    sf_t = std::max(sf_t, work_cycles(st, pe));
  }
  rows.push_back({"SFAST cycles per event (slowest PE)", "6", sf_b, sf_t, "cycles", "mostly non-corners"});
  rows.push_back({"SFAST peak throughput", "16.6 Meps", 100.0 / sf_b, 100.0 / sf_t, "Meps", "at 100 MHz"});
  // EFAST in SFAST's place (chapter 4): its per-event cost does not depend
  // on the variant, so one run fills both columns.
  // The recording at its own pace, so the timestamps (which decide the
  // circle tests) are the sensor's; the PE's work per event does not need
  // a saturated run.
  const std::string efast_in = stream.empty() ? sparse : " --input " + stream + std::string(kIdealIo);
  json ef = run_scenario(efast_in + " --set edflow.corner_detector=efast");
  const std::string ef_pe = pe_role::efast_pe(pe_role::kRwSae);
  const double ef_cycles = work_cycles(ef, ef_pe);
  const double both = ef["stats"][ef_pe]["outer_passes"]["value"].get<double>() /
                      ef["stats"][ef_pe]["items_in"]["value"].get<double>();
  rows.push_back({"EFAST time per event (rwSAE, the slowest PE)", "0.1-0.2 us (§4.4.3)",
                  ef_cycles * period_ps(ef) / 1e6, ef_cycles * period_ps(ef) / 1e6, "us",
                  fmt::format("10 or 19 cycles; {:.0f} % of events on both circles", 100 * both)});
  if (!stream.empty()) {
    const std::string replay = " --input " + stream + " --time-scale 1000" + std::string(kIdealIo);
    json rb = run_scenario(replay), rt = run_scenario(replay + " --variant thesis");
    auto per_event = us_per_event;
    const double corners = rb["stats"][pe_role::sfast_output()]["corners"]["value"].get<double>();
    rows.push_back({"ABMOF+SFAST time per event, " + fs::path(stream).filename().string(), "0.06-0.1 us",
                    per_event(rb), per_event(rt), "us",
                    fmt::format("{:.0f} % corners as built", 100 * corners / rb["run"]["events_in"].get<double>())});
    // The run's own verdict (report "bottleneck", sim/report_service.h): the
    // IP's PE with the most work, and its service II on its costliest kind
    // of item (as built: the matched events).
    const auto ip_bound = [](const json& r) {
      const auto& b = r["bottleneck"]["by_module"][pe_role::edflow_ip()];
      const std::string pe = b["pe"].get<std::string>();
      return std::tuple{pe.substr(pe.rfind('.') + 1), b["costliest_kind"]["kind"].get<std::string>(),
                        b["costliest_kind"]["mean_cycles"].get<double>()};
    };
    const auto [pe_b, kind_b, ii_b] = ip_bound(rb);
    const auto [pe_t, kind_t, ii_t] = ip_bound(rt);
    rows.push_back({"bounding PE of the IP (most work), its service II, " + fs::path(stream).filename().string(),
                    "about 100 (1 us)", ii_b, ii_t, "cycles",
                    fmt::format("as built: {} per {} event; thesis: {} per {} event", pe_b, kind_b, pe_t, kind_t)});
    const std::string with_efast = replay + " --set edflow.corner_detector=efast";
    json eb = run_scenario(with_efast), et = run_scenario(with_efast + " --variant thesis");
    const double ef_corners = eb["stats"][pe_role::efast_output()]["corners"]["value"].get<double>();
    rows.push_back({"ABMOF+EFAST time per event, " + fs::path(stream).filename().string(), "0.06-0.1 us",
                    per_event(eb), per_event(et), "us",
                    fmt::format("{:.0f} % corners (replayed 1000x faster)", 100 * ef_corners / eb["run"]["events_in"].get<double>())});
  }
  return rows;
}

std::function<int()> setup(CLI::App& sub) {
  auto stream = std::make_shared<std::string>();
  auto as_json = std::make_shared<bool>(false);
  sub.add_option("--stream", *stream, "also replay this recording as fast as the IPs allow");
  sub.add_flag("--json", *as_json, "print JSON");
  return [stream, as_json]() {
    const auto rows = measure(*stream);
    if (*as_json) {
      json j = json::array();
      for (auto& r : rows)
        j.push_back({{"figure", r.what}, {"thesis", r.thesis}, {"as_built", r.as_built},
                     {"thesis_variant", r.thesis_variant}, {"unit", r.unit}, {"note", r.note}});
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << "| figure | thesis | model, as built | model, thesis variant | unit | note |\n"
                 "|---|---|---|---|---|---|\n";
    for (auto& r : rows)
      std::cout << fmt::format("| {} | {} | {:.3g} | {:.3g} | {} | {} |\n", r.what, r.thesis, r.as_built,
                               r.thesis_variant, r.unit, r.note);
    return 0;
  };
}

const edflow::app::RegisterCommand reg{"figures", "measure the thesis's timing figures on the model", setup};

}  // namespace
