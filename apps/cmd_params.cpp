// edflow-vp params: every parameter of the virtual camera with its default,
// range and description (the names `--set` and `--config` take).
#include <iostream>

#include <fmt/format.h>

#include "apps/command.h"
#include "platforms/davis346zynq/run_platform.h"

namespace {

std::function<int()> setup(CLI::App& sub) {
  auto as_json = std::make_shared<bool>(false);
  sub.add_flag("--json", *as_json, "print JSON instead of a table");
  return [as_json]() {
    const auto params = edflow::davis::platform_parameters();
    if (*as_json) {
      std::cout << params.dump(2) << "\n";
      return 0;
    }
    for (auto& [name, p] : params.items())
      std::cout << fmt::format("{:<32} {:>10}  [{}, {}]  {}\n", name, p["default"].dump(),
                               p["range"][0].dump(), p["range"][1].dump(),
                               p["desc"].get<std::string>());
    return 0;
  };
}

const edflow::app::RegisterCommand reg{"params", "list the virtual camera's parameters", setup};

}  // namespace
