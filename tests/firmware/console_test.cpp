// The console firmware on its own, compiled as plain C and driven here
// through a fake HAL (a register array, a UART buffer, a clock): the A.5
// keys write the registers the DESIGN.md "Registers" section gives.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "firmware/edflow_regs.h"
#include "firmware/firmware.h"
#include "firmware/hal.h"

namespace {

struct FakeBoard {
  std::map<uint32_t, uint32_t> regs;
  std::vector<std::pair<uint32_t, uint32_t>> writes;
  std::string out;
  uint64_t now_us = 0;
};

FakeBoard* g_board = nullptr;

edflow_hal fake_hal() {
  edflow_hal h{};
  h.reg_read = [](void*, uint32_t a) { return g_board->regs[a]; };
  h.reg_write = [](void*, uint32_t a, uint32_t v) {
    g_board->regs[a] = v;
    g_board->writes.emplace_back(a, v);
  };
  h.uart_getc = [](void*) { return -1; };
  h.uart_putc = [](void*, char c) { g_board->out += c; };
  h.sleep_us = [](void*, uint32_t us) { g_board->now_us += us; };
  h.idle_us = [](void*, uint32_t us) { g_board->now_us += us; };
  h.time_us = [](void*) { return g_board->now_us; };
  return h;
}

class Console : public ::testing::Test {
 protected:
  void SetUp() override {
    g_board = &board;
    hal = fake_hal();
    edflow_hal_install(&hal);
    fw_init(&s);
    board.writes.clear();
    board.out.clear();
  }
  void type(const std::string& keys) {
    for (char c : keys) fw_key(&s, c);
  }
  FakeBoard board;
  edflow_hal hal{};
  fw_state s{};
};

}  // namespace

TEST_F(Console, BootPrintsTheMenuOfFigA12) {
  board.out.clear();
  fw_print_menu();
  for (const char* line : {"----- ZYNQ DAVIS 346 CONFIG AND STATUS -----", "'j' - Set ABMOF area event cnt threshold",
                           "'q' - Toggle SFAST output mode", "'x' - Change file on the sd card to be sent",
                           "'v' - Verbose Mode ON/OFF", "Type your command:"})
    EXPECT_NE(board.out.find(line), std::string::npos) << line;
}

TEST_F(Console, SetKWritesBothIpsAreaThreshold) {
  type("j1000\r");
  ASSERT_EQ(board.writes.size(), 2u);
  EXPECT_EQ(board.writes[0], std::make_pair(uint32_t{EDFLOW_ABMOF_CONFIG}, (1000u << 8) | 1u));
  EXPECT_EQ(board.writes[1], std::make_pair(uint32_t{EDFLOW_SFAST_CONFIG}, (1000u << 8) | 8u));
  EXPECT_NE(board.out.find("set to 1000"), std::string::npos);
}

TEST_F(Console, OutOfRangeValuesAreRefused) {
  type("J50\r");  // case insensitive; k below 100
  type("s300\r");  // threshold is 8 bits
  EXPECT_TRUE(board.writes.empty());
  EXPECT_NE(board.out.find("Invalid value"), std::string::npos);
}

TEST_F(Console, ModesAndThresholdKeepEachOther) {
  type("g");        // ABMOF for all events: SFAST bit 0
  type("q");        // only corners out: bit 1
  type("s7\r");     // threshold 7 with both modes kept
  type("g");        // back to corners only
  ASSERT_EQ(board.writes.size(), 4u);
  EXPECT_EQ(board.writes[0].second, 0x1u);
  EXPECT_EQ(board.writes[1].second, 0x3u);
  EXPECT_EQ(board.writes[2].second, (7u << 8) | 0x4u | 0x3u);
  EXPECT_EQ(board.writes[3].second, 0x2u);
  EXPECT_NE(board.out.find("ABMOF calculating mode: corners only"), std::string::npos);
}

TEST_F(Console, BackspaceEditsTheNumber) {
  type("n3\b45\r");
  ASSERT_EQ(board.writes.size(), 1u);
  EXPECT_EQ(board.writes[0].second, (45u << 8) | 2u);
}

TEST_F(Console, EventRateAndCornerRatioFromSfastCounters) {
  board.regs[EDFLOW_SFAST_EVENTS_IN_LO] = 250000;  // 250k events in the first 100 ms window
  board.regs[EDFLOW_SFAST_CORNERS_LO] = 25000;
  board.now_us += FW_SAMPLE_US;
  fw_tick(&s, board.now_us);
  type("e");
  type("o");
  EXPECT_NE(board.out.find("Event rate: 2500000 eps, max 2500000 eps"), std::string::npos) << board.out;
  EXPECT_NE(board.out.find("Corner event ratio: 10.00 %"), std::string::npos) << board.out;
  board.regs[EDFLOW_SFAST_EVENTS_IN_LO] = 260000;  // then only 10k
  board.now_us += FW_SAMPLE_US;
  fw_tick(&s, board.now_us);
  board.out.clear();
  type("e");
  EXPECT_NE(board.out.find("Event rate: 100000 eps, max 2500000 eps"), std::string::npos) << board.out;
}

TEST_F(Console, FeedbackModeWritesTheProposedK) {
  board.regs[EDFLOW_ABMOF_FEEDBACK_THRESHOLD_VLD] = 1;
  board.regs[EDFLOW_ABMOF_FEEDBACK_THRESHOLD] = 733;
  board.now_us += FW_FEEDBACK_POLL_US;
  fw_tick(&s, board.now_us);
  EXPECT_TRUE(board.writes.empty()) << "feedback is off by default";
  type("l");
  board.now_us += FW_FEEDBACK_POLL_US;
  fw_tick(&s, board.now_us);
  ASSERT_EQ(board.writes.size(), 2u);
  EXPECT_EQ(board.writes[0].second, (733u << 8) | 1u);
  EXPECT_EQ(board.writes[1].second, (733u << 8) | 8u);
}

// SD-card playback: packets read from the card become, per event, the
// word in two writes and a write of the valid flag (as the public
// firmware's Set_input_V + Set_input_V_vld), each when its timestamp is
// due; the end of the file goes back to live mode.
TEST_F(Console, PlaybackPushesEventsWhenDueThenReturnsToLive) {
  static std::vector<uint64_t> file;
  file = {0x0000000100403800ull, 0x0000000200801000ull, 0x0000000300C00800ull};
  hal.sd_read = [](void*, uint32_t f, uint64_t first, uint64_t* w, uint32_t n) -> int32_t {
    if (f != 0) return -1;
    uint32_t k = 0;
    for (; k < n && first + k < file.size(); ++k) w[k] = file[first + k];
    return static_cast<int32_t>(k);
  };
  type("w2\r");
  board.now_us = 1000;  // playback starts at 1 ms: timestamps + 1000
  type("b");
  EXPECT_EQ(board.regs[EDFLOW_STREAM_SWITCH_CONFIG], 1u);
  board.writes.clear();
  EXPECT_EQ(fw_playback_step(&s), 1u) << "the first event is due at 1001 us";
  EXPECT_TRUE(board.writes.empty());
  board.now_us = 1002;
  EXPECT_EQ(fw_playback_step(&s), 1u);  // two pushed, the third due at 1003
  ASSERT_EQ(board.writes.size(), 6u);
  EXPECT_EQ(board.writes[0], std::make_pair(uint32_t{EDFLOW_EVENTS_GENERATOR_EVENT_LO}, 0x00403800u));
  EXPECT_EQ(board.writes[1], std::make_pair(uint32_t{EDFLOW_EVENTS_GENERATOR_EVENT_HI}, 1001u));
  EXPECT_EQ(board.writes[2], std::make_pair(uint32_t{EDFLOW_EVENTS_GENERATOR_EVENT_VLD}, 1u));
  EXPECT_EQ(s.sd_packets, 2u) << "packets of 2: the second read when the first was pushed";
  board.now_us = 2000;
  EXPECT_EQ(fw_playback_step(&s), FW_NOT_PLAYING);  // the last event, then the end of the file
  ASSERT_EQ(board.writes.size(), 10u);
  EXPECT_EQ(board.writes[9], std::make_pair(uint32_t{EDFLOW_STREAM_SWITCH_CONFIG}, 0u));
  EXPECT_EQ(board.regs[EDFLOW_STREAM_SWITCH_CONFIG], 0u);
  EXPECT_NE(board.out.find("end of file, play mode: live"), std::string::npos);
  type("x5\rb");  // no file 5 on the card
  EXPECT_EQ(fw_playback_step(&s), FW_NOT_PLAYING);
  EXPECT_NE(board.out.find("SD card file 5 not found"), std::string::npos);
  EXPECT_EQ(s.play_mode, 0u);
}
