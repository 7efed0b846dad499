// edflow-vp scenario run FILE...: each scenario (scenarios/*.toml) is one
// child `edflow-vp run`, several at a time; its figures (apps/sweep/figures.h)
// are checked against its expectations. Exits non-zero naming every failed
// expectation with its value.
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "apps/command.h"
#include "apps/sweep/figures.h"
#include "apps/sweep/runner.h"
#include "apps/sweep/scenario_file.h"

namespace {

namespace fs = std::filesystem;
namespace sw = edflow::sweep;

struct Options {
  std::vector<std::string> files;
  sw::ScenarioOptions scenario;
  int jobs = 0;
  std::string keep;  // keep the reports here
};

// One scenario's verdict lines; true if every expectation held.
bool verdict(const sw::Scenario& s, const nlohmann::json& result) {
  std::vector<std::string> failed;
  if (result.value("exit_code", 1) != 0 || result["report"].is_null()) {
    failed.push_back(fmt::format("the run failed (exit {}): {}", result.value("exit_code", -1),
                                 result.value("error", std::string("no report"))));
  } else {
    failed = sw::check(s, sw::flatten(result["report"]));
  }
  std::cout << fmt::format("{} {} ({} expectations){}\n", failed.empty() ? "PASS" : "FAIL", s.name,
                           s.expect.size(), s.description.empty() ? "" : ": " + s.description);
  for (const auto& f : failed) std::cout << "  " << f << "\n";
  return failed.empty();
}

int run_scenarios(Options& o) {
  const fs::path work = o.keep.empty() ? fs::temp_directory_path() / fmt::format("edflow_scenarios_{}", ::getpid())
                                       : fs::path(o.keep);
  fs::create_directories(work);
  o.scenario.work = work;
  std::vector<sw::Scenario> all;
  std::vector<sw::RunSpec> specs;
  std::vector<std::string> keys;
  for (const auto& f : o.files) {
    all.push_back(sw::load_scenario(f, o.scenario));
    specs.push_back(all.back().spec);
    keys.push_back(sw::run_key(specs.back(), EDFLOW_VP_VERSION));
  }
  // A folder of earlier runs is not reused: each invocation runs afresh.
  for (const auto& k : keys) fs::remove(sw::result_path(work, k));
  const size_t jobs = o.jobs > 0 ? o.jobs : std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN));
  sw::run_pool(sw::self_path(), specs, keys, work, jobs, true);
  size_t passed = 0;
  for (size_t i = 0; i < all.size(); ++i)
    passed += verdict(all[i], sw::have_result(work, keys[i])
                                  ? sw::read_result(work, keys[i])
                                  : nlohmann::json{{"exit_code", 130}, {"error", "interrupted"}, {"report", nullptr}});
  std::cout << fmt::format("{} of {} scenarios passed\n", passed, all.size());
  if (o.keep.empty()) fs::remove_all(work);
  return passed == all.size() ? 0 : 1;
}

edflow::app::CommandSetup setup = [](CLI::App& sub) -> std::function<int()> {
  auto o = std::make_shared<Options>();
  sub.require_subcommand(1);
  CLI::App* run = sub.add_subcommand("run", "run scenarios and check their expectations");
  run->add_option("files", o->files, "scenario files (scenarios/*.toml)")->required()->check(CLI::ExistingFile);
  run->add_flag("--full", o->scenario.full, "the whole input, not the scenario's short [ci] window");
  run->add_option("--shared-dir", o->scenario.shared,
                  "folder the recordings are relative to (default: $EDFLOW_SHARED_DIR or a 'shared' folder above)");
  run->add_option("-j,--jobs", o->jobs, "scenarios at a time (default: the cores)");
  run->add_option("--keep", o->keep, "keep every run's report (KEY.json) and actions in this folder");
  return [o] { return run_scenarios(*o); };
};

const edflow::app::RegisterCommand reg{"scenario", "run scenario files and check their expectations", setup};

}  // namespace
