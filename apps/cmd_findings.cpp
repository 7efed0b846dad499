// edflow-vp findings: every finding a report can hold (code, place,
// severity, meaning; --json also the message templates), from the one
// registry (common/finding_registry.cpp).
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/command.h"
#include "common/finding_registry.h"

namespace {

int print(bool json) {
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (const edflow::FindingInfo& f : edflow::finding_registry()) {
      j.push_back({{"code", f.code}, {"place", f.place}, {"severity", edflow::severity_name(f.severity)},
                   {"summary", f.summary}});
      if (f.message) j.back()["message"] = f.message;  // the report's template, filled with the run's values
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  for (const edflow::FindingInfo& f : edflow::finding_registry())
    std::cout << fmt::format("{:<36} {:<8} {:<30} {}\n", f.code, edflow::severity_name(f.severity), f.place,
                             f.summary);
  return 0;
}

std::function<int()> setup(CLI::App& sub) {
  auto json = std::make_shared<bool>(false);
  sub.add_flag("--json", *json, "print JSON instead of a table");
  return [json]() { return print(*json); };
}

const edflow::app::RegisterCommand reg{"findings", "list every finding code a report can hold", setup};

}  // namespace
