#include "apps/sweep/scenario_file.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "apps/sweep/input_section.h"
#include "common/output_file.h"
#include "platforms/davis346zynq/ps/ps_iss.h"

namespace edflow::sweep {

namespace fs = std::filesystem;

bool Expectation::holds(double x) const {
  if (op == "eq") return x == value;
  if (op == "le") return x <= value;
  if (op == "lt") return x < value;
  if (op == "ge") return x >= value;
  if (op == "gt") return x > value;
  return std::fabs(x - value) <= tolerance;  // approx
}

std::string Expectation::text() const {
  return op == "approx" ? fmt::format("approx {:g} +- {:g}", value, tolerance) : fmt::format("{} {:g}", op, value);
}

namespace {

// expect."name" = { le = 35 } or { ge = 1, le = 9 } or { approx = 5, tolerance = 0.5 }
void parse_expect(const TomlFile& f, const toml::table& t, Scenario& s) {
  for (const auto& [name, node] : t) {
    if (!node.is_table()) f.fail(node, fmt::format("expect.\"{}\" must be a table like {{ le = 35 }}", name.str()));
    const toml::table& bounds = *node.as_table();
    f.only(bounds, {"eq", "le", "lt", "ge", "gt", "approx", "tolerance"}, fmt::format("expect.\"{}\"", name.str()));
    if (bounds.empty()) f.fail(node, fmt::format("expect.\"{}\" gives no bound", name.str()));
    const auto tol = f.number(bounds, "tolerance");
    if (tol.has_value() != bounds.contains("approx"))
      f.fail(node, fmt::format("expect.\"{}\": approx and tolerance go together", name.str()));
    for (const char* op : {"eq", "le", "lt", "ge", "gt", "approx"})
      if (auto v = f.number(bounds, op))
        s.expect.push_back({std::string(name.str()), op, *v, tol.value_or(0), f.where(node)});
  }
}

// [[action]] at = "200 ms", console = "set k 1000" | usb = "write sfast.config 0x504":
// written as today's --script and --usb-control files.
void parse_actions(const TomlFile& f, const toml::array& list, const fs::path& work, Scenario& s) {
  std::string console, usb;
  for (const auto& node : list) {
    if (!node.is_table()) f.fail(node, "[[action]] entries must be tables");
    const toml::table& a = *node.as_table();
    f.only(a, {"at", "console", "usb"}, "[[action]]");
    const auto at = f.text(a, "at");
    if (!at) f.fail(node, "an action needs at = \"<time> <us|ms|s>\"");
    const auto c = f.text(a, "console"), u = f.text(a, "usb");
    if (c.has_value() == u.has_value()) f.fail(node, "an action is either console = \"...\" or usb = \"...\"");
    (c ? console : usb) += fmt::format("at {} {}\n", *at, c ? *c : *u);
  }
  fs::create_directories(work);
  const std::string stem = (work / fs::path(s.path).stem()).string();
  if (!console.empty()) {
    output::write_file(stem + ".script.txt", console, false);
    s.spec.args.emplace_back("--script", stem + ".script.txt");
  }
  if (!usb.empty()) {
    output::write_file(stem + ".usb.txt", usb, false);
    s.spec.args.emplace_back("--usb-control", stem + ".usb.txt");
  }
}

void parse_header(const TomlFile& f, const toml::table& t, Scenario& s) {
  f.only(t, {"name", "description", "platform", "variant", "sensor", "power", "firmware"}, "[scenario]");
  s.name = f.text(t, "name").value_or(fs::path(s.path).stem().string());
  s.description = f.text(t, "description").value_or("");
  if (auto p = f.text(t, "platform"); p && *p != "davis346zynq")
    f.fail(*t.get("platform"), "platform '" + *p + "': the only platform is davis346zynq");
  if (auto v = f.text(t, "variant")) s.spec.args.emplace_back("--variant", *v);
  if (auto v = f.text(t, "sensor")) s.spec.args.emplace_back("--sensor", *v);
  if (f.flag(t, "power").value_or(false)) s.spec.args.emplace_back("--power", "");
  // The PS firmware: "host" (the host-compiled build) or "arm" (the shipped
  // ELF on the Cortex-A9 simulator; without a choice, run's default).
  if (auto fw = f.text(t, "firmware")) {
    const std::string elf = davis::shipped_firmware_elf();
    if (*fw == "host") s.spec.args.emplace_back("--firmware", "host");
    else if (*fw != "arm") f.fail(*t.get("firmware"), "firmware '" + *fw + "': host or arm");
    else if (elf.empty())
      f.fail(*t.get("firmware"), "firmware 'arm': the ARM ELF was not built (gcc-arm-none-eabi, docs/firmware_iss.md)");
    else s.spec.args.emplace_back("--firmware", elf);
  }
}

}  // namespace

Scenario load_scenario(const std::string& path, const ScenarioOptions& o) {
  if (!fs::is_regular_file(path)) throw std::invalid_argument("scenario " + path + " does not exist");
  const TomlFile f = TomlFile::parse(path);
  Scenario s;
  s.path = path;
  f.only(f.root, {"scenario", "parameters", "input", "ci", "action", "expect"}, "the scenario");
  if (auto* h = f.table(f.root, "scenario")) parse_header(f, *h, s);
  else s.name = fs::path(path).stem().string();
  const toml::table* input = f.table(f.root, "input");
  if (!input) throw std::invalid_argument(path + ": no [input]");
  const toml::table* ci = o.full ? nullptr : f.table(f.root, "ci");
  if (o.full) (void)f.table(f.root, "ci");
  add_input_args(parse_input(f, *input, ci), shared_dir(o.shared, path), fs::path(path).parent_path(), o.work, s.spec);
  if (auto* p = f.table(f.root, "parameters"))
    for (const auto& [name, v] : *p) s.spec.args.emplace_back("--set", std::string(name.str()) + "=" + value_text(v));
  if (auto* a = f.array(f.root, "action")) parse_actions(f, *a, o.work, s);
  if (auto* e = f.table(f.root, "expect")) parse_expect(f, *e, s);
  if (s.expect.empty()) throw std::invalid_argument(path + ": no expectations ([expect])");
  return s;
}

std::vector<std::string> check(const Scenario& s, const Figures& f) {
  std::vector<std::string> failed;
  for (const auto& e : s.expect) {
    double x = 0;
    try {
      x = figure(f, e.figure);
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument(e.where + ": " + err.what());
    }
    if (!e.holds(x)) failed.push_back(fmt::format("{}: {} = {:g}, expected {}", e.where, e.figure, x, e.text()));
  }
  return failed;
}

}  // namespace edflow::sweep
