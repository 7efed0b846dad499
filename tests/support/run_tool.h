// Runs `edflow-vp run ARGS --quiet --report TMP` as a user would and returns
// the JSON report (discarded JSON if the run wrote none). A non-zero exit
// is a test failure naming the command.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace edflow::test {

nlohmann::json run_edflow(const std::string& args);

}  // namespace edflow::test
