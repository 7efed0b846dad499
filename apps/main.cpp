// edflow-vp: the virtual DAVIS346Zynq camera's command line.
#include <algorithm>
#include <exception>
#include <iostream>
#include <map>

#include "apps/command.h"

namespace edflow::app {
std::vector<CommandInfo>& command_registry() {
  static std::vector<CommandInfo> registry;
  return registry;
}
}  // namespace edflow::app

int main(int argc, char** argv) {
  using namespace edflow::app;
  CLI::App app{"EDFLOW-VP: virtual platform of the DAVIS346Zynq event camera and its EDFLOW hardware"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(EDFLOW_VP_VERSION));

  auto& reg = command_registry();
  std::sort(reg.begin(), reg.end(), [](auto& a, auto& b) { return a.name < b.name; });
  std::map<CLI::App*, std::function<int()>> runners;
  for (auto& cmd : reg) {
    CLI::App* sub = app.add_subcommand(cmd.name, cmd.description);
    runners[sub] = cmd.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const std::exception& e) {
    std::cerr << "edflow-vp: error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
