// edflow-vp fifo-size: the least depth of every FIFO whose depth is a
// parameter at which the recordings lose nothing more (drops and skips per
// place and reason) and keep their throughput and p99 latency (within the
// tolerances), one FIFO at a time at the others' as-built depths; then all
// at their advised depths together, confirmed by full runs, and what that
// saves in BRAM18K, LUT and FF by the resource model (fifo_size_saving.h). A FIFO the as-built runs do not
// exercise (not_exercised(): the PS's without firmware) is not probed. The
// as-built run of each recording records its work trace; a probe that
// changes only what the re-timer covers (retime/chain_retimer.h) is
// re-timed from it in-process (fifo_retimed_probes.h), any other probe, and
// one the re-timer flags, is a full run (a child `edflow-vp run`); the
// joint confirmation is always full runs. fifo_search.h has the method.
//   edflow-vp fifo-size --input REC [--input REC2] [--time-scale 4] --json F
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/child_runs.h"
#include "apps/command.h"
#include "apps/fifo_retimed_probes.h"
#include "apps/fifo_search.h"
#include "apps/fifo_size_saving.h"
#include "apps/fifo_size_table.h"
#include "common/output_file.h"
#include "common/output_guard.h"
#include "platforms/davis346zynq/run_platform.h"
#include "power/report_section.h"
#include "retime/chain_retimer.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace edflow::app;

struct Options {
  std::vector<std::string> inputs, generate, run_args;  // run_args: --time-scale, --from, --to, the PS's
  bool with_ps = false;  // --script or --usb-control: the PS runs its firmware in every run
  std::vector<std::string> only;  // --fifo: size these depth parameters alone
  int jobs = 0;
  double run_timeout = 0;  // s; 0: max(60 s, 20 x the as-built run)
  Tolerance tol;
  std::string csv, json_out;
  bool quiet = false;
};

// How the recordings are named in messages, in the order of the runs.
std::vector<std::string> labels(const Options& o) {
  std::vector<std::string> out = o.inputs;
  out.insert(out.end(), o.generate.begin(), o.generate.end());
  return out;
}

// One configuration run on every recording.
struct Probe {
  std::vector<std::string> sets;
  std::vector<ChildRun> runs;  // one per recording
  std::vector<Figures> figures;
};

class Sizer {
 public:
  explicit Sizer(const Options& o) : o_(o), retimed_(labels(o)) {
    for (const auto& i : o.inputs) sources_.push_back({"--input", i});
    for (const auto& g : o.generate) sources_.push_back({"--generate", g});
    dir_ = fs::temp_directory_path() / ("edflow_fifo_size_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    jobs_ = o.jobs > 0 ? static_cast<size_t>(o.jobs) : cores();
  }
  ~Sizer() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // Runs the probes (every recording of each), `jobs` at a time; those
  // the re-timer can answer are re-timed instead.
  void run(std::vector<Probe>& probes, size_t runs_left_after, bool full_only = false) {
    std::vector<Probe*> full;
    std::vector<std::vector<std::string>> sets;
    for (const auto& p : probes) sets.push_back(p.sets);
    std::vector<Retiming> rt = full_only ? std::vector<Retiming>(probes.size()) : retimed_.retime(sets, jobs_);
    for (size_t i = 0; i < probes.size(); ++i)
      if (full_only || !take(probes[i], rt[i])) full.push_back(&probes[i]);
    std::vector<ChildRun*> all;
    for (auto* pp : full) {
      Probe& p = *pp;
      p.runs.resize(sources_.size());
      for (size_t s = 0; s < sources_.size(); ++s) {
        ChildRun& r = p.runs[s];
        r.report = dir_ / fmt::format("run{}.json", serial_);
        r.log = dir_ / fmt::format("run{}.log", serial_++);
        r.args = {sources_[s].first, sources_[s].second};
        r.args.insert(r.args.end(), o_.run_args.begin(), o_.run_args.end());
        for (const auto& set : p.sets) r.args.insert(r.args.end(), {"--set", set});
        if (record_) r.args.insert(r.args.end(), {"--record-work", trace_path(s).string()});
        all.push_back(&r);
      }
    }
    size_t done = 0;
    full_runs_ += full.size();
    run_children(all, jobs_, [&](ChildRun& r) {
      ++done, ++runs_done_, wall_sum_ += r.wall_s;
      if (o_.quiet) return;
      const double left = static_cast<double>(all.size() - done + runs_left_after * sources_.size());
      const double eta = wall_sum_ / runs_done_ * left / static_cast<double>(jobs_);
      std::cerr << fmt::format("[fifo-size] {} runs done, ~{:.0f} left, ETA {:.0f} s\n", runs_done_, left, eta);
    }, timeout_s_);
    for (auto* pp : full) {
      Probe& p = *pp;
      p.figures.clear();
      for (auto& r : p.runs) {
        p.figures.push_back(figures_of(r.result, r.exit_code, r.error));
        p.figures.back().wall_s = r.wall_s;
      }
    }
  }

  // "" when every recording passes against its as-built run.
  std::string verdict_of(const Probe& p) const {
    for (size_t s = 0; s < p.figures.size(); ++s)
      if (auto v = verdict(p.figures[s], base_[s], o_.tol); !v.empty())
        return sources_.size() > 1 ? sources_[s].second + ": " + v : v;
    return "";
  }

  const std::vector<Figures>& baseline() {
    std::vector<Probe> b(1);
    record_ = !o_.with_ps;  // the re-timer replays plain runs only (work_recording.h)
    run(b, 0, true);
    record_ = false;
    for (size_t s = 0; s < sources_.size(); ++s)
      if (!b[0].figures[s].ran)
        throw std::runtime_error("the as-built run of " + sources_[s].second + " failed: " + b[0].figures[s].error);
    base_ = b[0].figures;
    for (const auto& r : b[0].runs) base_reports_.push_back(r.result);
    // A probe that runs far longer than the as-built run is stuck (a small
    // FIFO can starve a packetiser): killed, it counts as failing.
    double slowest = 0;
    for (const auto& f : base_) slowest = std::max(slowest, f.wall_s);
    timeout_s_ = o_.run_timeout > 0 ? o_.run_timeout : std::max(60.0, 20 * slowest);
    base_config_ = b[0].runs[0].result["config"];
    if (o_.with_ps) {
      retimed_.turn_off("the PS runs (--script, --usb-control): every probe is a full run");
      return base_;
    }
    std::vector<fs::path> traces;
    for (size_t s = 0; s < sources_.size(); ++s) traces.push_back(trace_path(s));
    retimed_.load(traces);
    return base_;
  }

  // Events lost beyond the as-built runs', over every recording (a run
  // that failed: the most there can be).
  uint64_t extra_loss(const Probe& p) const {
    uint64_t n = 0;
    for (size_t s = 0; s < p.figures.size(); ++s) {
      if (!p.figures[s].ran) return UINT64_MAX;
      for (const auto& [where, c] : p.figures[s].losses) {
        const auto it = base_[s].losses.find(where);
        const uint64_t before = it == base_[s].losses.end() ? 0 : it->second;
        if (c > before) n += c - before;
      }
    }
    return n;
  }

  // How the probes were answered, for the JSON.
  json method_json() const {
    return {{"retimed_probes", n_retimed_}, {"full_run_probes", full_runs_}, {"retime_wall_s", retimed_.wall_s()},
            {"retimer", retimed_.off().empty() ? json(edflow::retime::kCovered) : json("off: " + retimed_.off())},
            {"fell_back", fell_back_}};
  }
  const json& base_config() const { return base_config_; }
  const std::vector<json>& base_reports() const { return base_reports_; }  // the as-built runs'

  // Bisection of every search at once; `fixed` are the other FIFOs' sets
  // (empty: as built).
  void search(std::vector<Search*> searches, const std::vector<std::string>& fixed) {
    for (;;) {
      std::vector<Search*> active;
      for (auto* s : searches)
        if (!s->done()) active.push_back(s);
      if (active.empty()) return;
      const size_t k = std::max<size_t>(1, jobs_ / (active.size() * sources_.size()));
      std::vector<Probe> probes;
      std::vector<std::pair<Search*, int>> what;
      size_t left = 0;
      for (auto* s : active) {
        for (int d : s->next(k)) {
          Probe p{fixed, {}, {}};
          for (auto& set : s->param.sets(d)) p.sets.push_back(set);
          probes.push_back(std::move(p));
          what.emplace_back(s, d);
        }
        left += static_cast<size_t>(std::ceil(std::log2(std::max(2, s->hi() - s->lo())))) - 1;
      }
      run(probes, left);
      for (size_t i = 0; i < probes.size(); ++i) {
        what[i].first->record(what[i].second, verdict_of(probes[i]));
        for (const auto& [name, q] : probes[i].figures[0].fifos)  // which report FIFOs it sized
          if (auto b = base_[0].fifos.find(name); b != base_[0].fifos.end() && b->second.first != q.first)
            what[i].first->report_fifos.insert(name);
      }
    }
  }

 private:
  fs::path trace_path(size_t s) const { return dir_ / fmt::format("trace{}.work", s); }

  // The probe's figures from its re-timing: false (and nothing set) if a
  // set is not one the re-timer covers or it flagged a change.
  bool take(Probe& p, Retiming& r) {
    if (r.error) std::rethrow_exception(r.error);
    if (!r.covered) return false;
    if (!r.fell_back.empty()) {
      fell_back_.push_back(std::move(r.fell_back));
      return false;
    }
    p.figures = std::move(r.figures);
    ++n_retimed_;
    return true;
  }

  const Options& o_;
  std::vector<std::pair<std::string, std::string>> sources_;
  fs::path dir_;
  size_t jobs_ = 1, serial_ = 0, runs_done_ = 0;
  double wall_sum_ = 0, timeout_s_ = 0;
  std::vector<Figures> base_;
  std::vector<json> base_reports_;
  json base_config_;
  bool record_ = false;  // the runs record their work traces (the as-built one)
  RetimedProbes retimed_;  // off: every probe is a full run
  size_t n_retimed_ = 0, full_runs_ = 0;
  std::vector<std::string> fell_back_;
};

struct Joint {
  std::vector<int> depths;  // per FIFO, as confirmed
  bool confirmed = false;
  std::vector<std::string> history;  // what each confirmation found
  std::vector<Figures> figures;
};

std::vector<std::string> sets_of(const std::vector<Search>& s, const std::vector<int>& depths, size_t skip) {
  std::vector<std::string> out;
  for (size_t i = 0; i < s.size(); ++i)
    if (i != skip && s[i].not_exercised.empty())  // one the runs do not exercise stays as built
      for (auto& set : s[i].param.sets(depths[i])) out.push_back(set);
  return out;
}

// One FIFO to raise after the joint run lost `v` (`lost` events more than
// as built): the one that alone at its as-built depth removes the loss,
// sized again with the others where they are; else the one whose raise
// loses least, held at its as-built depth (several FIFOs share the load:
// each holds what the others at their advised depths cannot, so they are
// raised together, one per round) and sized again once the joint run
// passes. False when no raise lowers the loss.
bool raise_one(Sizer& sizer, std::vector<Search>& s, Joint& j, const std::string& v, uint64_t lost,
               std::vector<size_t>& held) {
  std::vector<Probe> raise;
  std::vector<size_t> which;
  for (size_t i = 0; i < s.size(); ++i) {
    if (j.depths[i] >= s[i].param.as_built) continue;
    std::vector<int> d = j.depths;
    d[i] = s[i].param.as_built;
    raise.push_back({sets_of(s, d, s.size()), {}, {}});
    which.push_back(i);
  }
  sizer.run(raise, 0);
  for (size_t k = 0; k < raise.size(); ++k) {
    if (!sizer.verdict_of(raise[k]).empty()) continue;
    const size_t fix = which[k];
    Search again{s[fix].param, {{j.depths[fix], v}}, {}, false, {}, {}};
    sizer.search({&again}, sets_of(s, j.depths, fix));
    j.history.push_back(fmt::format("{} raised from {} to {}", s[fix].param.name, j.depths[fix], again.hi()));
    j.depths[fix] = again.hi();
    return true;
  }
  size_t best = raise.size();
  uint64_t least = lost;
  for (size_t k = 0; k < raise.size(); ++k)
    if (const uint64_t n = sizer.extra_loss(raise[k]); n < least) least = n, best = k;
  if (best == raise.size()) {
    j.history.push_back("no single FIFO at its as-built depth removes or lowers the loss: not confirmed");
    return false;
  }
  const size_t h = which[best];
  j.history.push_back(fmt::format("no single FIFO removes the loss; {} held at its as-built {} (the loss falls from "
                                  "{} to {}), to be raised with others",
                                  s[h].param.name, s[h].param.as_built, lost, least));
  j.depths[h] = s[h].param.as_built;
  held.push_back(h);
  return true;
}

// All FIFOs at their advised depths, confirmed by full runs. A loss there
// is traced to the FIFOs to raise (raise_one); once the joint run passes,
// each FIFO held at its as-built depth is sized down again with the others
// where they are, and the joint run repeated.
Joint joint(Sizer& sizer, std::vector<Search>& s) {
  Joint j;
  for (auto& x : s) j.depths.push_back(x.not_exercised.empty() ? x.hi() : x.param.as_built);
  std::vector<size_t> held;
  for (size_t round = 0; round <= 3 * s.size(); ++round) {
    std::vector<Probe> p(1);
    p[0].sets = sets_of(s, j.depths, s.size());
    sizer.run(p, 0, /*full_only=*/true);  // the confirmation is a full run
    const std::string v = sizer.verdict_of(p[0]);
    j.figures = p[0].figures;
    j.history.push_back(v.empty() ? "confirmed" : "lost: " + v);
    if (v.empty() && held.empty()) return j.confirmed = true, j;
    if (v.empty()) {
      const size_t h = held.back();
      held.pop_back();
      Search again{s[h].param, {}, {}, false, {}, {}};
      sizer.search({&again}, sets_of(s, j.depths, h));
      j.history.push_back(fmt::format("{} sized again with the others at their joint depths: {}", s[h].param.name,
                                      again.hi()));
      j.depths[h] = again.hi();
      continue;
    }
    if (!raise_one(sizer, s, j, v, sizer.extra_loss(p[0]), held)) return j;
  }
  j.history.push_back("no confirmation within the rounds allowed: not confirmed");
  return j;
}

json result_json(const std::vector<Search>& s, const Joint& j, const Sizer& sizer, const std::vector<Figures>& base) {
  json out = {{"fifos", json::array()}};
  const json& cfg = sizer.base_config();
  const json b0 = priced(cfg, {});
  for (size_t i = 0; i < s.size(); ++i) {
    const auto& p = s[i].param;
    if (!s[i].not_exercised.empty()) {
      json row = {{"name", p.name}, {"report_fifos", json::array()}, {"as_built", p.as_built},
                  {"advised", nullptr}, {"joint", nullptr}, {"max_occupancy_as_built", nullptr},
                  {"limit_below_advised", nullptr}, {"probes", 0}};
      add_savings(row, nullptr, false);
      row["not_exercised"] = s[i].not_exercised;
      out["fifos"].push_back(row);
      continue;
    }
    const int adv = s[i].hi();
    double occ = -1;
    for (const auto& f : s[i].report_fifos) occ = std::max(occ, base[0].fifos.at(f).second);
    // The resource model prices a FIFO only if its depth changes the
    // estimate (its total's or the USB FIFO row's figures).
    const json at_joint = priced(cfg, p.sets(j.depths[i]));
    const bool modelled = priced(cfg, p.sets(p.as_built * 2)) != b0 || at_joint != b0;
    const std::string limit = s[i].probed.count(adv - 1) ? s[i].probed.at(adv - 1)
                              : adv == p.min                ? "range minimum"
                                                            : "";
    json row = {{"name", p.name},
                {"report_fifos", s[i].report_fifos},
                {"as_built", p.as_built},
                {"advised", adv},
                {"joint", j.depths[i]},
                {"max_occupancy_as_built", occ < 0 ? json(nullptr) : json(occ)},
                {"limit_below_advised", limit},
                {"probes", s[i].probed.size()}};
    add_savings(row, saved(b0, at_joint), modelled);
    if (!p.level.empty()) row["level"] = p.sets(j.depths[i]).back();
    if (s[i].non_monotone) row["non_monotone"] = s[i].non_monotone_note;
    out["fifos"].push_back(row);
  }
  const json bj = priced(cfg, sets_of(s, j.depths, s.size()));
  auto bram = [](const json& p) { return p.is_string() ? p : p["total"]["bram18k"]; };
  json joint = {{"confirmed", j.confirmed}, {"history", j.history}, {"bram18k_as_built", bram(b0)},
                {"bram18k_joint", bram(bj)}, {"resources_as_built", b0}, {"resources_joint", bj}};
  add_savings(joint, saved(b0, bj), true);
  joint["note"] = "saved: as built less at the joint depths, by the resource model (power/resources): "
                  "bram18k/lut/ff_saved of Table 6.5's total (the DVS and IP input FIFOs as block RAM, the "
                  "HLS streams as shift registers or LUTRAM, block RAM past 8192 bits); usb_fifo: its row "
                  "usb.fifo, outside that total (block RAM only: its control logic is in no public figure); "
                  "the PS's UART FIFO is not in the model";
  out["joint"] = joint;
  for (size_t r = 0; r < base.size(); ++r)
    out["runs"].push_back({{"throughput_as_built", base[r].throughput}, {"p99_us_as_built", base[r].p99_us},
                           {"throughput_joint", j.figures.empty() ? 0.0 : j.figures[r].throughput},
                           {"p99_us_joint", j.figures.empty() ? 0.0 : j.figures[r].p99_us}});
  return out;
}

int fifo_size(const Options& o) {
  if (o.inputs.empty() && o.generate.empty()) throw std::invalid_argument("give --input FILE (repeatable) or --generate PATTERN");
  edflow::output::PathCheck paths;
  for (const auto& i : o.inputs) paths.input(i, "--input");
  for (size_t i = 0; i + 1 < o.run_args.size(); i += 2)  // the PS's files, before any run
    if (const auto& f = o.run_args[i]; f == "--script" || f == "--usb-control" || (f == "--firmware" && o.run_args[i + 1] != "host"))
      paths.input(o.run_args[i + 1], f);
  paths.output(o.csv, "--csv").output(o.json_out, "--json").check();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Search> s;
  for (auto& p : fifo_params(edflow::davis::platform_parameters())) s.push_back({p, {}, {}, false, {}, {}});
  if (s.empty()) throw std::runtime_error("edflow-vp params lists no FIFO depth");
  if (!o.only.empty()) {
    std::vector<Search> kept;
    for (const auto& name : o.only) {
      auto it = std::find_if(s.begin(), s.end(), [&](const Search& x) { return x.param.name == name; });
      if (it == s.end()) {
        std::string list;
        for (const auto& x : s) list += (list.empty() ? "" : ", ") + x.param.name;
        throw std::invalid_argument("--fifo " + name + " is not a FIFO depth parameter (they are: " + list + ")");
      }
      kept.push_back(*it);
    }
    s = std::move(kept);
  }
  Sizer sizer(o);
  const auto base = sizer.baseline();
  std::vector<Search*> all;
  for (auto& x : s)
    if ((x.not_exercised = not_exercised(x.param, sizer.base_reports())).empty()) all.push_back(&x);
  sizer.search(all, {});
  const Joint j = joint(sizer, s);
  json r = result_json(s, j, sizer, base);
  r["inputs"] = o.inputs;
  r["generate"] = o.generate;
  r["run_args"] = o.run_args;
  r["tolerance"] = {{"latency_pct", o.tol.latency_pct}, {"throughput_pct", o.tol.throughput_pct}};
  r["method"] = sizer.method_json();
  r["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  print_table(r);
  if (!o.csv.empty()) edflow::output::write_file(o.csv, csv_of(r));
  if (!o.json_out.empty()) edflow::output::write_file(o.json_out, r.dump(2) + "\n");
  return j.confirmed ? 0 : 1;
}

edflow::app::CommandSetup setup = [](CLI::App& sub) -> std::function<int()> {
  auto o = std::make_shared<Options>();
  sub.add_option("--input", o->inputs, "recording to size for (repeat: the advised depth holds for all)");
  sub.add_option("--generate", o->generate, "or a generated stream, as run --generate (repeatable)");
  auto pass = [o](const std::string& flag) {
    return [o, flag](const std::string& v) { o->run_args.insert(o->run_args.end(), {flag, v}); };
  };
  sub.add_option_function<std::string>("--time-scale", pass("--time-scale"),
                                       "replay N times faster, as run --time-scale (4: a 4x stress)");
  sub.add_option_function<std::string>("--from", pass("--from"), "start, us after the first event");
  sub.add_option_function<std::string>("--to", pass("--to"), "end, us after the first event");
  // The PS runs only with these (as in run); its UART FIFO is then sized,
  // by full runs (the re-timer replays plain runs).
  auto pass_ps = [o, pass](const std::string& flag) {
    return [o, flag, pass](const std::string& v) { o->with_ps = true, pass(flag)(v); };
  };
  sub.add_option_function<std::string>("--script", pass_ps("--script"),
                                       "run the PS firmware in every run with this console script, as run --script");
  sub.add_option_function<std::string>("--usb-control", pass_ps("--usb-control"),
                                       "run the PS firmware in every run with these host EP0 requests, as run --usb-control");
  sub.add_option_function<std::string>("--firmware", pass("--firmware"),
                                       "the PS firmware of those runs, as run --firmware (with --script or --usb-control)");
  sub.add_option("--fifo", o->only,
                 "size only this FIFO depth parameter (repeatable; default all); those the re-timer "
                 "covers (the EDFLOW IP's and the back end's) are re-timed, not run");
  sub.add_option("-j,--jobs", o->jobs, "runs at a time (default: the cores)");
  sub.add_option("--tolerance-latency", o->tol.latency_pct, "p99 latency may grow by this % (default 0)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--tolerance-throughput", o->tol.throughput_pct, "output events/s may fall by this % (default 0)")
      ->check(CLI::Range(0.0, 100.0));
  sub.add_option("--run-timeout", o->run_timeout, "kill a probe run after this many s; it counts as failing "
                                                "(default: 20 x the as-built run, at least 60 s)");
  sub.add_option("--csv", o->csv, "write the table as CSV");
  sub.add_option("--json", o->json_out, "write the result (every FIFO, the joint confirmation) as JSON");
  sub.add_flag("--quiet,-q", o->quiet, "no progress lines");
  return [o] { return fifo_size(*o); };
};

const edflow::app::RegisterCommand reg{"fifo-size", "the least depth of every FIFO that loses nothing on a recording", setup};

}  // namespace
