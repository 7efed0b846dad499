// The DVS state machine's FIFO-full check (TimedFifo::at_least_at_writer:
// with fewer items unread than the full level, the read time of the one
// whose read brought it below decides, without a search) against the
// search form, at_least_at_writer_search, on every event: the whole report
// and every per-event row the same, in runs where
// the DVS FIFO fills and events are dropped there (a dense synthetic
// stream, a shallow FIFO, a full level of one item, no temporal
// decoupling, events seen on every other cycle) and in a recording's replay.
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "platforms/davis346zynq/run_platform.h"
#include "tests/firmware/camera_run.h"

using namespace edflow;
using nlohmann::json;

namespace {

const std::string kDemo = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";

// Runs the request both ways; returns the fast form's drops at the DVS FIFO.
uint64_t expect_same_both_ways(const std::string& name, const std::function<void(davis::RunRequest&)>& setup) {
  json runs[2];
  for (int search = 0; search < 2; ++search)
    runs[search] = test::run_camera(name + (search ? "_search" : "_fast"),
                                    [&](davis::RunRequest& req, const std::string&) {
                                      setup(req);
                                      req.dvs_full_check_by_search = search != 0;
                                    });
  const json &fast = runs[0], &simple = runs[1];
  EXPECT_TRUE(fast["ok"].get<bool>()) << name << ": " << fast["error"];
  EXPECT_TRUE(simple["ok"].get<bool>()) << name << ": " << simple["error"];
  EXPECT_GT(fast["rows"].size(), 100u) << name;
  EXPECT_TRUE(fast["rows"] == simple["rows"]) << name << ": per-event rows differ";
  json a = fast["report"], b = simple["report"];
  for (json* r : {&a, &b}) {
    r->erase("run");
    r->erase("created");
  }
  const json patch = json::diff(b, a);
  EXPECT_TRUE(patch.empty()) << name << ": " << patch.dump().substr(0, 2000);
  return fast["report"]["stats"]["top.davis_controller.dvs_state_machine"]["dropped_fifo_full"]["value"].get<uint64_t>();
}

// A synthetic stream run both ways; the DVS FIFO must drop events there.
void expect_drops_both_ways(const std::string& name, const std::string& generate,
                            std::vector<std::string> assignments) {
  EXPECT_GT(expect_same_both_ways(name,
                                  [&](davis::RunRequest& r) {
                                    r.generate = generate;
                                    r.assignments = assignments;
                                  }),
            1000u);
}

}  // namespace

TEST(DvsFullCheck, DenseSyntheticStream) {
  expect_drops_both_ways("dvsfull_dense", "random:rate_meps=20,events=60000,seed=3", {"match.dense=true"});
}

TEST(DvsFullCheck, ShallowFifoWithoutTemporalDecoupling) {
  expect_drops_both_ways("dvsfull_q0", "random:rate_meps=8,events=30000,seed=4",
                         {"match.dense=true", "aer.dvs_fifo_depth=64", "aer.dvs_fifo_almost_full=5", "quantum_us=0"});
}

TEST(DvsFullCheck, FullAtOneItem) {
  expect_drops_both_ways("dvsfull_one", "random:rate_meps=4,events=20000,seed=9",
                         {"aer.dvs_fifo_depth=8", "aer.dvs_fifo_almost_full=7"});
}

// A 2-cycle handshake: events are seen on every other cycle, so some at the
// very time a read frees the FIFO (not full then).
TEST(DvsFullCheck, EventsAtTheReadThatFreesTheFifo) {
  expect_drops_both_ways("dvsfull_fast_aer", "random:rate_meps=30,events=60000,seed=5",
                         {"match.dense=true", "aer.row_cycles=1", "aer.col_cycles=1", "aer.second_col_cycles=1"});
}

TEST(DvsFullCheck, RecordingReplayed) {
  expect_same_both_ways("dvsfull_demo01", [](davis::RunRequest& r) {
    r.input = kDemo;
    r.assignments = {"match.dense=true"};
    r.replay.to_us = 200000;
  });
}
