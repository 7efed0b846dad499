// Runs a SystemC model in a child process. SystemC allows one elaboration
// per process (STYLE.md 13); forking per scenario lets one GoogleTest
// binary hold many scenarios. The child returns its results as JSON; a
// crash, a non-zero exit or a timeout in the child fails the test with a
// message instead of taking the test binary down.
#pragma once
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace edflow::test {

struct IsolatedResult {
  bool ok = false;
  std::string error;     // why it failed (signal, exit code, exception text)
  nlohmann::json value;  // what the child returned
};

IsolatedResult run_isolated(const std::function<nlohmann::json()>& body, unsigned timeout_s = 300);

}  // namespace edflow::test
