// The DVS state machine's FIFO-full check (DvsStateMachine::fifo_full: the
// time the FIFO stays full kept between events, from the read that frees
// it) against its simple form, TimedFifo::at_least_at_writer on every
// event: the whole report and every per-event row the same, in runs where
// the DVS FIFO fills and events are dropped there (a dense synthetic
// stream, a shallow FIFO, a full level of one item, no temporal
// decoupling, events seen on every other cycle) and in a recording's replay.
#include <gtest/gtest.h>

#include "platforms/davis346zynq/dvs_state_machine.h"
#include "platforms/davis346zynq/run_platform.h"
#include "tests/firmware/camera_run.h"

using namespace edflow;
using nlohmann::json;

namespace {

const std::string kDemo = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";

// Runs the request both ways; returns the fast form's drops at the DVS FIFO.
uint64_t expect_same_both_ways(const std::string& name, const std::function<void(davis::RunRequest&)>& setup) {
  json runs[2];
  for (int simple = 0; simple < 2; ++simple)
    runs[simple] = test::run_camera(name + (simple ? "_simple" : "_fast"),
                                    [&](davis::RunRequest& req, const std::string&) {
                                      setup(req);
                                      davis::DvsStateMachine::use_simple_full_check(simple != 0);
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
  return fast["report"]["stats"]["top.dvs_state_machine"]["dropped_fifo_full"]["value"].get<uint64_t>();
}

}  // namespace

TEST(DvsFullCheck, DenseSyntheticStream) {
  EXPECT_GT(expect_same_both_ways("dvsfull_dense",
                                  [](davis::RunRequest& r) {
                                    r.generate = "random:rate_meps=20,events=60000,seed=3";
                                    r.assignments = {"match.dense=true"};
                                  }),
            1000u);
}

TEST(DvsFullCheck, ShallowFifoWithoutTemporalDecoupling) {
  EXPECT_GT(expect_same_both_ways("dvsfull_q0",
                                  [](davis::RunRequest& r) {
                                    r.generate = "random:rate_meps=8,events=30000,seed=4";
                                    r.assignments = {"match.dense=true", "aer.dvs_fifo_depth=64", "aer.dvs_fifo_almost_full=5",
                                                     "quantum_us=0"};
                                  }),
            1000u);
}

TEST(DvsFullCheck, FullAtOneItem) {
  EXPECT_GT(expect_same_both_ways("dvsfull_one",
                                  [](davis::RunRequest& r) {
                                    r.generate = "random:rate_meps=4,events=20000,seed=9";
                                    r.assignments = {"aer.dvs_fifo_depth=8", "aer.dvs_fifo_almost_full=7"};
                                  }),
            1000u);
}

// A 2-cycle handshake: events are seen on every other cycle, so some at the
// very time a read frees the FIFO (not full then).
TEST(DvsFullCheck, EventsAtTheReadThatFreesTheFifo) {
  EXPECT_GT(expect_same_both_ways("dvsfull_fast_aer",
                                  [](davis::RunRequest& r) {
                                    r.generate = "random:rate_meps=30,events=60000,seed=5";
                                    r.assignments = {"match.dense=true", "aer.row_cycles=1", "aer.col_cycles=1",
                                                     "aer.second_col_cycles=1"};
                                  }),
            1000u);
}

TEST(DvsFullCheck, RecordingReplayed) {
  expect_same_both_ways("dvsfull_demo01", [](davis::RunRequest& r) {
    r.input = kDemo;
    r.assignments = {"match.dense=true"};
    r.replay.to_us = 200000;
  });
}
