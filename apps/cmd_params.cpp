// edflow-vp params: every parameter of the virtual camera with its default,
// unit, range, hardware effect and description (the names `--set` and
// `--config` take in every command); --toml prints the tree as a TOML file
// that `-c` reads back, after the same --variant, -c and --set as `run`.
#include <iostream>

#include <fmt/format.h>

#include "apps/command.h"
#include "platforms/davis346zynq/run_platform.h"

namespace {

struct Options {
  bool json = false, toml = false;
  edflow::davis::ParamSources src;
};

int print(const Options& o) {
  edflow::davis::ParamSources src = o.src;
  src.simulated = false;  // a listing, not a run: what-ifs of the estimate show too
  if (o.toml) {
    std::cout << edflow::davis::parameter_tree_toml(src);
    return 0;
  }
  const auto params = edflow::davis::parameter_tree_json(src);
  if (o.json) {
    std::cout << params.dump(2) << "\n";
    return 0;
  }
  for (auto& [name, p] : params.items()) {
    const std::string unit = p["unit"].get<std::string>();
    std::cout << fmt::format("{:<36} {:>12} {:<8} [{}, {}]  hw:{}  {}\n", name, p["value"].dump(), unit,
                             p["range"][0].dump(), p["range"][1].dump(), p["hardware"].get<std::string>(),
                             p["desc"].get<std::string>());
  }
  return 0;
}

std::function<int()> setup(CLI::App& sub) {
  auto o = std::make_shared<Options>();
  sub.add_flag("--json", o->json, "print JSON instead of a table");
  sub.add_flag("--toml", o->toml, "print the tree as TOML (reads back with -c)");
  sub.add_option("--variant", o->src.variant, "starting point: as-built (default) or thesis");
  sub.add_option("--config,-c", o->src.config_file, "TOML file of parameters");
  sub.add_option("--sensor", o->src.sensor, "WxH: the IPs built for this sensor");
  sub.add_option("--set", o->src.assignments, "parameter override name=value (repeatable)");
  return [o]() {
    try {
      return print(*o);
    } catch (const std::exception& e) {
      std::cerr << "edflow-vp params: " << e.what() << "\n";
      return 2;
    }
  };
}

const edflow::app::RegisterCommand reg{"params", "list the virtual camera's parameters", setup};

}  // namespace
