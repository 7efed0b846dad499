#include "apps/sweep/sweep_file.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "apps/sweep/input_section.h"
#include "common/strict_toml.h"
#include "platforms/davis346zynq/run_platform.h"

namespace edflow::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Point = std::vector<std::pair<std::string, std::string>>;  // axis name, value

struct Axis {
  std::string name;
  std::vector<std::string> values;
};

const std::vector<std::string> kInputAxes = {"input.from_us", "input.to_us", "input.time_scale", "input.rate_cap_eps"};

void check_name(const TomlFile& f, const toml::node& at, const std::string& name, const json& params) {
  if (edflow::ParamTree::names_parameter(params, name) || std::find(kInputAxes.begin(), kInputAxes.end(), name) != kInputAxes.end()) return;
  f.fail(at, "no parameter '" + name + "' (edflow-vp params lists them; input axes: input.from_us, input.to_us, "
             "input.time_scale, input.rate_cap_eps)");
}

std::string num(double v) { return fmt::format("{}", v); }

// values = [...] or start/stop/step (stop included when the steps land on it).
Axis grid_axis(const TomlFile& f, const toml::table& t, const json& params) {
  f.only(t, {"name", "values", "start", "stop", "step"}, "[[axis]]");
  Axis a{f.text(t, "name").value_or(""), {}};
  if (a.name.empty()) f.fail(t, "an axis needs name = \"...\"");
  check_name(f, t, a.name, params);
  if (const toml::array* v = f.array(t, "values")) {
    for (const auto& x : *v) a.values.push_back(value_text(x));
  } else {
    const auto start = f.number(t, "start"), stop = f.number(t, "stop"), step = f.number(t, "step");
    if (!start || !stop || !step) f.fail(t, "axis '" + a.name + "': give values = [...] or start, stop and step");
    if (*step <= 0 || *stop < *start) f.fail(t, "axis '" + a.name + "': step must be > 0 and stop >= start");
    const long n = std::lround(std::floor((*stop - *start) / *step + 1e-9));
    if (n > 100000) f.fail(t, "axis '" + a.name + "': more than 100000 values");
    for (long i = 0; i <= n; ++i) a.values.push_back(num(*start + i * *step));
  }
  if (a.values.empty()) f.fail(t, "axis '" + a.name + "' has no values");
  return a;
}

// A uniform double in [0, 1) from the generator's own bits: the same on every
// standard library (std::uniform_real_distribution is not).
double unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

std::vector<Point> samples(const TomlFile& f, const toml::table& t, const json& params, std::vector<std::string>& names) {
  f.only(t, {"method", "count", "seed", "axis"}, "[sample]");
  const std::string method = f.text(t, "method").value_or("latin-hypercube");
  if (method != "random" && method != "latin-hypercube")
    f.fail(t, "[sample] method '" + method + "': random or latin-hypercube");
  const long count = std::lround(f.number(t, "count").value_or(0));
  if (count < 1 || count > 100000) f.fail(t, "[sample] count must be 1..100000");
  std::mt19937_64 g(static_cast<uint64_t>(f.number(t, "seed").value_or(1)));
  std::vector<Point> out(count);
  const toml::array* axes = f.array(t, "axis");
  if (!axes || axes->empty()) f.fail(t, "[sample] needs [[sample.axis]] entries");
  for (const auto& node : *axes) {
    const toml::table& a = *node.as_table();
    f.only(a, {"name", "min", "max", "integer"}, "[[sample.axis]]");
    const std::string name = f.text(a, "name").value_or("");
    check_name(f, a, name, params);
    if (params.contains(name) && params[name]["value"].is_array())
      f.fail(a, "sample axis '" + name + "' is an array: a sampled axis varies one element, " + name + "[i]");
    const auto lo = f.number(a, "min"), hi = f.number(a, "max");
    if (!lo || !hi || *hi < *lo) f.fail(a, "sample axis '" + name + "': give min <= max");
    const bool integer = f.flag(a, "integer").value_or(false);
    std::vector<long> strata(count);
    for (long i = 0; i < count; ++i) strata[i] = i;
    for (long i = count - 1; i > 0; --i) std::swap(strata[i], strata[g() % (i + 1)]);  // Fisher-Yates
    for (long i = 0; i < count; ++i) {
      const double u = method == "random" ? unit(g) : (strata[i] + unit(g)) / count;
      const double v = *lo + u * (*hi - *lo);
      out[i].emplace_back(name, integer ? std::to_string(std::lround(v)) : num(v));
    }
    names.push_back(name);
  }
  return out;
}

// Every combination of the grid axes (the first slowest), each crossed with every sample.
std::vector<Point> combine(const std::vector<Axis>& grid, const std::vector<Point>& sampled) {
  std::vector<Point> out{{}};
  for (const Axis& a : grid) {
    std::vector<Point> next;
    for (const auto& p : out)
      for (const auto& v : a.values) {
        next.push_back(p);
        next.back().emplace_back(a.name, v);
      }
    out = std::move(next);
  }
  if (sampled.empty()) return out;
  std::vector<Point> crossed;
  for (const auto& p : out)
    for (const auto& s : sampled) {
      crossed.push_back(p);
      crossed.back().insert(crossed.back().end(), s.begin(), s.end());
    }
  return crossed;
}

void header(const TomlFile& f, const toml::table& t, Sweep& s, RunSpec& base) {
  f.only(t, {"name", "results", "csv", "jobs", "power", "variant", "sensor", "figures"}, "[sweep]");
  const fs::path dir = fs::path(s.path).parent_path();
  s.name = f.text(t, "name").value_or(fs::path(s.path).stem().string());
  s.results = dir / f.text(t, "results").value_or(fs::path(s.path).stem().string() + ".results");
  s.csv = f.text(t, "csv") ? (dir / *f.text(t, "csv")).string() : (s.results / "sweep.csv").string();
  s.jobs = static_cast<size_t>(f.number(t, "jobs").value_or(0));
  if (auto v = f.text(t, "variant")) base.args.emplace_back("--variant", *v);
  if (auto v = f.text(t, "sensor")) base.args.emplace_back("--sensor", *v);
  const bool power = f.flag(t, "power").value_or(false);
  if (power) base.args.emplace_back("--power", "");
  if (const toml::array* figs = f.array(t, "figures")) {
    for (const auto& x : *figs) s.figures.push_back(value_text(x));
  } else {
    s.figures = {"run.events_in", "output.flow_vectors", "output.corners", "drops.total", "skips.total",
                 "latency.p99_us"};
    if (power) s.figures.insert(s.figures.end(), {"resources.bram18k", "resources.dsp48", "power.total_w"});
  }
}

void slurm_section(const TomlFile& f, const toml::table& t, SlurmOptions& o) {
  f.only(t, {"partition", "mem", "time", "cpus_per_task", "chunk"}, "[slurm]");
  o.partition = f.text(t, "partition").value_or(o.partition);
  o.mem = f.text(t, "mem").value_or(o.mem);
  o.time = f.text(t, "time").value_or(o.time);
  o.cpus_per_task = static_cast<int>(f.number(t, "cpus_per_task").value_or(o.cpus_per_task));
  o.chunk = static_cast<int>(f.number(t, "chunk").value_or(o.chunk));
}

void pareto_section(const TomlFile& f, const toml::table& t, Sweep& s) {
  for (const auto& [name, v] : t) {
    const std::string dir = v.is_string() ? v.as_string()->get() : "";
    if (dir != "min" && dir != "max") f.fail(v, "pareto.\"" + std::string(name.str()) + "\" must be \"min\" or \"max\"");
    s.pareto.push_back({std::string(name.str()), dir == "max"});
    if (std::find(s.figures.begin(), s.figures.end(), name.str()) == s.figures.end())
      s.figures.emplace_back(name.str());
  }
}

}  // namespace

namespace {

std::vector<InputSpec> inputs(const TomlFile& f) {
  std::vector<InputSpec> out;
  const toml::node* n = f.root.get("input");
  if (!n) throw std::invalid_argument(f.path + ": no [input] (or [[input]] for several)");
  if (n->is_table()) out.push_back(parse_input(f, *n->as_table(), nullptr));
  else if (n->is_array_of_tables())
    for (const auto& t : *n->as_array()) out.push_back(parse_input(f, *t.as_table(), nullptr));
  else f.fail(*n, "input must be a table or an array of tables");
  return out;
}

std::string input_label(const InputSpec& in) {
  return !in.recording.empty() ? in.recording : !in.scene.empty() ? in.scene : in.generate;
}

void apply_input_axis(InputSpec& in, const std::string& name, const std::string& value) {
  const double v = std::stod(value);
  if (name == "input.from_us") in.from_us = v;
  else if (name == "input.to_us") in.to_us = v;
  else if (name == "input.time_scale") in.time_scale = v;
  else in.rate_cap_eps = v;
}

}  // namespace

Sweep load_sweep(const std::string& path, const std::string& shared) {
  if (!fs::is_regular_file(path)) throw std::invalid_argument("sweep file " + path + " does not exist");
  const TomlFile f = TomlFile::parse(path);
  Sweep s;
  s.path = path;
  f.only(f.root, {"sweep", "parameters", "input", "axis", "sample", "pareto", "slurm"}, "the sweep file");
  RunSpec base;
  static const toml::table empty;
  header(f, f.table(f.root, "sweep") ? *f.table(f.root, "sweep") : empty, s, base);
  const json params = edflow::davis::platform_parameters();
  if (auto* p = f.table(f.root, "parameters"))
    for (const auto& [name, v] : *p) {
      check_name(f, v, std::string(name.str()), params);
      base.args.emplace_back("--set", std::string(name.str()) + "=" + value_text(v));
    }
  const auto ins = inputs(f);
  std::vector<Axis> grid;
  if (ins.size() > 1) {
    grid.push_back({"input", {}});
    for (size_t i = 0; i < ins.size(); ++i) grid[0].values.push_back(std::to_string(i));
  }
  if (auto* axes = f.array(f.root, "axis"))
    for (const auto& a : *axes) {
      if (!a.is_table()) f.fail(a, "[[axis]] entries must be tables");
      grid.push_back(grid_axis(f, *a.as_table(), params));
    }
  std::vector<std::string> sampled_names;
  std::vector<Point> sampled;
  if (auto* t = f.table(f.root, "sample")) sampled = samples(f, *t, params, sampled_names);
  for (const auto& a : grid) s.axis_names.push_back(a.name);
  s.axis_names.insert(s.axis_names.end(), sampled_names.begin(), sampled_names.end());
  if (auto* t = f.table(f.root, "pareto")) pareto_section(f, *t, s);
  if (auto* t = f.table(f.root, "slurm")) slurm_section(f, *t, s.slurm);

  const fs::path sh = shared_dir(shared, path);
  for (const Point& p : combine(grid, sampled)) {
    RunSpec r;
    InputSpec in = ins[0];
    for (const auto& [name, value] : p)
      if (name == "input") in = ins[std::stoul(value)];
    for (const auto& [name, value] : p)
      if (name.rfind("input.", 0) == 0) apply_input_axis(in, name, value);
    r.args = base.args;
    add_input_args(in, sh, fs::path(path).parent_path(), s.results, r);
    for (const auto& [name, value] : p) {
      if (name == "input") r.columns.emplace_back(name, input_label(in));
      else r.columns.emplace_back(name, value);
      if (name != "input" && name.rfind("input.", 0) != 0) r.args.emplace_back("--set", name + "=" + value);
    }
    s.runs.push_back(std::move(r));
  }
  if (s.runs.size() > 1000000) throw std::invalid_argument(path + ": more than a million runs");
  for (const auto& r : s.runs) s.keys.push_back(run_key(r, EDFLOW_VP_VERSION));
  return s;
}

}  // namespace edflow::sweep
