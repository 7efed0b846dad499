// An IP's status values for the report, keyed by its register description:
// the value of each status register as the IP's state gives it (the
// reference's SfastStatus/AbmofStatus). A value the description does not
// hold, or one it holds that the state does not give, is a bug
// (std::logic_error), so the report's names are the description's.
#pragma once
#include <set>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "models/bus/register_spec.h"

namespace edflow::davis {

template <class Status>
nlohmann::json described_status(const bus::BlockSpec& spec, const Status& s) {
  std::set<std::string> described;
  for (const bus::StatusValue& v : spec.status_values()) described.insert(v.name);
  nlohmann::json j = nlohmann::json::object();
  s.visit([&](const char* name, auto value) {
    if (!described.erase(name)) throw std::logic_error(spec.path(name) + " is not a status value of the description");
    j[name] = value;
  });
  if (!described.empty())
    throw std::logic_error(spec.path(*described.begin()) + ": the IP's status does not give it");
  return j;
}

}  // namespace edflow::davis
