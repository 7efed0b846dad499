// EVMUXDataToXYTSStream's status over the bus (hls_abmof
// eventFIFOtoStream/src/main.cpp: status->rowNum / colNum count the row
// and column address words it takes from the DAVIS controller's FIFO): a
// master on top.axi_interconnect reads, after the input is over, the row
// words and the column words (one per event) the multiplexer passed, as
// the DVS state machine counted them at the sensor.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include <systemc>
#include <tlm_utils/simple_initiator_socket.h>

#include "io/event_stream.h"
#include "io/replay_filter.h"
#include "models/bus/axi_lite_initiator.h"
#include "platforms/davis346zynq/davis346zynq.h"
#include "platforms/davis346zynq/register_map.h"
#include "sim/run.h"
#include "sim/stats.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;

namespace {

const std::string kInput = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";
constexpr int64_t kInputUs = 300'000;

uint64_t mux_address(const char* reg) { return davis::event_mux_block().base + davis::event_mux_block().at(reg).offset; }

// Reads the event mux's status once the input is over (its read waits for
// the multiplexer to pass that time).
struct StatusReader : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<StatusReader> out{"out"};
  json result = json::object();
  SC_HAS_PROCESS(StatusReader);
  explicit StatusReader(const sc_core::sc_module_name& n) : sc_module(n) { SC_THREAD(run); }
  uint64_t read64(const char* lo, const char* hi, sc_core::sc_time& delay) {
    const auto l = bus::axi_lite_read(out, mux_address(lo), delay);
    const auto h = bus::axi_lite_read(out, mux_address(hi), delay);
    result["ok"] = result.value("ok", true) && l.ok() && h.ok();
    return (uint64_t{h.data} << 32) | l.data;
  }
  void run() {
    sc_core::sc_time delay = sim::to_sc_time(2 * kInputUs * sim::kPsPerUs);
    result["rows"] = read64("rows_lo", "rows_hi", delay);
    result["columns"] = read64("columns_lo", "columns_hi", delay);
    result["rows_vld"] = bus::axi_lite_read(out, mux_address("rows_vld"), delay).data;
    result["rows_vld_again"] = bus::axi_lite_read(out, mux_address("rows_vld"), delay).data;
  }
};

double stat(const char* group, const char* name) {
  const auto* g = sim::StatRegistry::instance().find(group);
  return g ? static_cast<double>(static_cast<const sim::Counter*>(g->find(name))->value()) : -1;
}

json camera_run() {
  davis::PlatformConfig cfg;
  io::ReplayOptions replay;
  replay.to_us = kInputUs;
  io::ReplayFilter input(io::open_reader(kInput), replay);
  davis::Davis346Zynq top("top", cfg, input, nullptr, nullptr, davis::DvsStateMachine::FullCheck::Fast);
  StatusReader m("master");
  m.out.bind(top.interconnect().in);
  const auto outcome = sim::run_to_completion(4 * kInputUs * sim::kPsPerUs);
  json j = m.result;
  j["deadlock"] = outcome.deadlock;
  j["row_words"] = stat("top.davis_controller.dvs_state_machine", "row_words");
  j["col_words"] = stat("top.davis_controller.dvs_state_machine", "col_words");
  j["dropped"] = stat("top.davis_controller.dvs_state_machine", "dropped_fifo_full");
  j["live_events"] = stat("top.davis_controller.multiplexer", "live_events");
  return j;
}

}  // namespace

TEST(EventMuxStatus, RowAndColumnWordsReadOverTheBusAreThoseTheMultiplexerPassed) {
  auto r = test::run_isolated([] { return camera_run(); }, 120);
  ASSERT_TRUE(r.ok) << r.error;
  const json& j = r.value;
  ASSERT_FALSE(j.value("deadlock", true)) << j.dump();
  ASSERT_TRUE(j.value("ok", false)) << j.dump();
  // No drop at the DVS FIFO: every handshake's words reached the multiplexer.
  ASSERT_EQ(j["dropped"], 0) << j.dump();
  ASSERT_GT(j["col_words"].get<double>(), 1000) << "the run saw too few events to tell";
  EXPECT_EQ(j["columns"].get<double>(), j["col_words"].get<double>()) << j.dump();
  EXPECT_EQ(j["columns"].get<double>(), j["live_events"].get<double>()) << j.dump();
  EXPECT_EQ(j["rows"].get<double>(), j["row_words"].get<double>()) << j.dump();
  EXPECT_LT(j["rows"].get<double>(), j["columns"].get<double>()) << "row groups hold several events";
  // Changed since reset, then cleared by the read.
  EXPECT_EQ(j["rows_vld"], 1);
  EXPECT_EQ(j["rows_vld_again"], 0);
}
