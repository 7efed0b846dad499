// The roles apps look PEs up by (platforms/davis346zynq/pe_roles.h) name
// PEs the platform builds: a run's report holds each role's statistics
// (a role that names no PE would read as 0, as `figures`' slowest-ABMOF-PE
// row did under a stale prefix).
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "platforms/davis346zynq/pe_roles.h"
#include "tests/support/run_tool.h"

namespace {

using nlohmann::json;
namespace role = edflow::davis::pe_role;

json report(const std::string& args) {
  return edflow::test::run_edflow("--generate random:rate_meps=1,events=300 " + args);
}

TEST(PeRoles, EveryRoleNamesABuiltPe) {
  const json r = report("--set match.dense=true");
  const json& stats = r["stats"];
  for (const std::string& pe : {role::abmof_input(), role::flow_output(), role::col_sad(0), role::col_sad(1),
                                role::col_sad(2), role::sfast_pe(role::kCornerFirst), role::sfast_pe(role::kRwSae),
                                role::sfast_output()})
    EXPECT_TRUE(stats.contains(pe)) << pe;
  EXPECT_GT(stats[role::flow_output()]["items_in"]["value"].get<double>(), 0);
  EXPECT_TRUE(r["bottleneck"]["by_module"].contains(role::edflow_ip()));
  int in_scale = 0;
  for (auto& [name, pe] : r["pes"].items()) in_scale += name.rfind(role::abmof_scale(1) + ".", 0) == 0;
  EXPECT_GE(in_scale, 4);  // rw_slices, reorder_stream, col_sad, row_summer, ...
  const json e = report("--set edflow.corner_detector=efast");
  for (const std::string& pe : {role::efast_pe(role::kRwSae), role::efast_output()})
    EXPECT_TRUE(e["stats"].contains(pe)) << pe;
}

}  // namespace
