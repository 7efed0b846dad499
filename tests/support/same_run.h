// Two runs of one scenario that must agree (a fast path against the simple
// one, or two quanta): the listed per-item results, every statistic (shown
// as a JSON patch when they differ) and the end time.
#pragma once
#include <initializer_list>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace edflow::test {

inline void expect_same_run(const nlohmann::json& ref, const nlohmann::json& j,
                            std::initializer_list<const char*> results, const std::string& where) {
  for (const char* k : results) EXPECT_EQ(j[k], ref[k]) << where << ": " << k;
  const nlohmann::json patch = nlohmann::json::diff(ref["stats"], j["stats"]);
  EXPECT_TRUE(patch.empty()) << where << ": " << patch.dump().substr(0, 2000);
  EXPECT_EQ(j["end"], ref["end"]) << where;
}

}  // namespace edflow::test
