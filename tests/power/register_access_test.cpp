// Power figures from the model's activity. One AXI4-Lite transaction is
// one priced register access (the profile's register_access: "one
// AXI4-Lite transaction through the interconnect"), whichever blocks see it
// on its way (the PS issues it, the interconnect decodes it, a register
// file answers it); every action the profile prices is counted by some
// block of the model (no energy entry that nothing can ever use); a
// module's row holds its own actions. A firmware run with console keys and
// the host's EP0 vendor requests is the check (tests/power/test_run_power.cpp
// runs the same configuration for the declarations).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A real recording: SFAST finds corners in it, so ABMOF matches (random
// events give none, and its SAD actions would go uncounted).
const std::string kSample = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("edflow_regaccess_" + std::to_string(::getpid()) + "_" + name);
}

double counter(const json& stats, const std::string& group, const std::string& name) {
  return stats.at(group).at(name).at("value").get<double>();
}

// --power with the host-compiled firmware, a console script and EP0
// requests: reads and writes to SFAST, ABMOF and the PL's own blocks.
const json& firmware_run() {
  static const json r = [] {
    const fs::path keys = temp("keys.txt"), ep0 = temp("ep0.txt"), tl = temp("timeline.csv");
    std::ofstream(keys) << "at 0 ms show k\nat 1 ms set k 1000\nat 2 ms show k\n";
    std::ofstream(ep0) << "at 0 ms read sfast.threshold\nat 1 ms write sfast.config 0x504\n"
                          "at 2 ms read event_mux.columns_lo\n";
    // With a timeline: the windows bucket the interconnect's counters by the
    // time of each transaction.
    const json j = edflow::test::run_edflow("--power --power-timeline " + tl.string() + " --firmware host --script " + keys.string() +
                                            " --usb-control " + ep0.string() +
                                            " --input " + kSample);
    fs::remove(keys);
    fs::remove(ep0);
    fs::remove(tl);
    return j;
  }();
  return r;
}

}  // namespace

TEST(RegisterAccess, OneBusTransactionIsOnePricedAccess) {
  const json& r = firmware_run();
  ASSERT_TRUE(r.contains("power"));
  const json& stats = r["stats"];
  const double transactions = counter(stats, "top.axi_interconnect", "transfers") +
                              counter(stats, "top.axi_interconnect", "decode_errors");
  // The PS is the bus's only master (axi_lite_interconnect.h): EP0 goes through it.
  EXPECT_EQ(transactions, counter(stats, "ps_subsystem.ps", "reads") + counter(stats, "ps_subsystem.ps", "writes"));
  ASSERT_GT(transactions, 10) << "too few accesses to tell";
  double priced = 0;
  for (auto& [module, actions] : r["power"]["activity"].items())
    if (actions.contains("register_access")) priced += actions["register_access"].get<double>();
  EXPECT_EQ(priced, transactions) << r["power"]["activity"].dump();
}

TEST(RegisterAccess, EveryActionOfTheProfileIsCountedByTheModel) {
  const json& r = firmware_run();
  ASSERT_TRUE(r.contains("power"));
  std::set<std::string> counted;
  for (auto& [module, actions] : r["power"]["activity"].items())
    for (auto& [action, n] : actions.items())
      if (n.get<double>() > 0) counted.insert(action);
  for (auto& [action, pj] : r["power"]["profile"]["energy_pj"].items())
    EXPECT_TRUE(counted.count(action)) << "the profile prices '" << action << "', which no block counts";
}

// The USB FIFO's row (power/resources.h: usb.fifo, its block RAM) carries
// the FIFO's own pushes and pops, not an activity of 0 beside the USB
// link's row; they still add up into the usb row.
TEST(RegisterAccess, UsbFifoRowCarriesItsPushesAndPops) {
  const json& r = firmware_run();
  ASSERT_TRUE(r.contains("power"));
  const double pushes = counter(r["stats"], "top.usb_fifo", "pushes");
  ASSERT_GT(pushes, 0);
  const json& a = r["power"]["activity"];
  ASSERT_TRUE(a.contains("usb.fifo")) << a.dump();
  EXPECT_EQ(a["usb.fifo"].value("fifo_push", 0.0), pushes);
  EXPECT_EQ(a["usb.fifo"].value("fifo_pop", 0.0), counter(r["stats"], "top.usb_fifo", "pops"));
  EXPECT_FALSE(a["usb"].contains("fifo_push")) << "the link's row holds the link's bytes and packets";
  const json& m = r["power"]["power"]["modules"];
  EXPECT_GT(m["usb.fifo"]["activity_w"].get<double>(), 0);
  EXPECT_GT(m["usb"]["actions_w"].value("fifo_push", 0.0), 0) << "the FIFO is inside the usb row";
}
