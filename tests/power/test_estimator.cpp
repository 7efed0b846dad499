// The estimator: quiet vs busy streams differ only in the activity part; the
// operating-point formulas equal the reference's per-event work; power moves
// with the design as the formulas say; stats and time series.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "power/estimator.h"
#include "power/operating_point.h"
#include "power/report_section.h"
#include "power/reference_activity.h"
#include "power/reference_timeline.h"
#include "power/run_timeline.h"
#include "power/thesis_figures.h"

using namespace edflow::power;

namespace {

const TechProfile& fpga() {
  static const TechProfile p = load_profile(profile_path("xc7z100-1"));
  return p;
}

// A bar of events sweeping right at `rate` events/s for `seconds`: enough
// structure for corners and matches once the slices have rotated.
Activity stream_activity(double rate, double seconds) {
  edflow::ref::EdflowReference ref;
  const edflow::memory::MultiscaleSliceMemory mem;
  ReferenceActivity act(mem);
  const int64_t n = static_cast<int64_t>(rate * seconds);
  for (int64_t i = 0; i < n; ++i) {
    const int64_t t = static_cast<int64_t>(static_cast<double>(i) / rate * 1e6);
    const int x = 60 + static_cast<int>((t / 200) % 200) + static_cast<int>(i % 3);
    const int y = 60 + static_cast<int>((i * 7) % 120);
    act.add(ref.process(edflow::Event{t, static_cast<uint16_t>(x), static_cast<uint16_t>(y), 1}));
  }
  return act.activity(seconds);
}

PowerEstimate power_of(const Activity& a, const DesignConfig& cfg = {}) {
  return estimate_power(fpga(), estimate_resources(cfg, fpga().calibration), a, 100.0);
}

}  // namespace

TEST(Estimator, ReproducesFig620AtTheBusyPoint) {
  const auto busy = power_of(operating_activity({}, busy_point()));
  const auto quiet = power_of(operating_activity({}, quiet_point()));
  EXPECT_NEAR(busy.total_dynamic_w, thesis::kTotalDynamicW, 0.01);
  EXPECT_NEAR(busy.edflow_dynamic_w, thesis::kEdflowW, 0.01);
  EXPECT_NEAR(busy.total_dynamic_w - quiet.total_dynamic_w, thesis::kActivitySwingW, 0.01);
}

TEST(Estimator, QuietAndBusyStreamsDifferOnlyInTheActivityPart) {
  const auto quiet = power_of(stream_activity(2e4, 0.5));
  const auto busy = power_of(stream_activity(4e5, 0.5));
  EXPECT_GT(busy.activity_w, 1.5 * quiet.activity_w);
  EXPECT_DOUBLE_EQ(busy.idle_w, quiet.idle_w);
  EXPECT_DOUBLE_EQ(busy.fixed_w, quiet.fixed_w);
  EXPECT_DOUBLE_EQ(busy.device_static_w, quiet.device_static_w);
  EXPECT_NEAR(busy.total_dynamic_w - quiet.total_dynamic_w, busy.activity_w - quiet.activity_w, 1e-12);
  for (const char* ip : {"sfast", "abmof"})
    EXPECT_DOUBLE_EQ(busy.at(ip).idle_w, quiet.at(ip).idle_w) << ip;
}

TEST(Estimator, OperatingPointFormulasMatchTheReferenceWork) {
  edflow::ref::AbmofAsBuilt abmof;
  const DesignConfig cfg;
  for (bool matched : {false, true}) {
    for (int s = 0; s < 3; ++s) {
      edflow::ref::ScaleWork w;
      edflow::Event e{1000, 200, 130, 1};
      abmof.rw_slices(s, e, 0, matched, &w);
      const auto f = abmof_scale_work(cfg, s, matched);
      SCOPED_TRACE(testing::Message() << "scale " << s << " matched " << matched);
      EXPECT_EQ(w.words_read, f.words_read);
      EXPECT_EQ(w.words_written, f.words_written);
      EXPECT_EQ(w.words_cleared, f.words_cleared);
    }
  }
  // SAD ops: the thesis's 41307 (§6.6 footnote 3) plus the NPC padding of scale 0.
  double sads = 0;
  for (int s = 0; s < 3; ++s) sads += abmof_scale_work(cfg, s, true).sad_ops_computed;
  EXPECT_EQ(sads, 41307 + 2 * 25 * 49);
}

TEST(Estimator, PowerMovesWithTheDesignAsTheFormulasSay) {
  const auto op = busy_point();
  const auto base = power_of(operating_activity({}, op));
  const double e_dsp = fpga().energy_pj[static_cast<size_t>(Action::SadDsp)];
  const double e_lut = fpga().energy_pj[static_cast<size_t>(Action::SadLut)];
  const double k = fpga().calibration.activity;
  DesignConfig c;
  c.match.npc.set(0, 5);  // 25 / 5: no padding column -> 2 fewer columns of 25 x 49 SADs
  const auto npc5 = power_of(operating_activity(c, op), c);
  const double d_sads = -2.0 * 25 * 49 * op.events_per_s * op.corner_fraction;
  EXPECT_NEAR(npc5.at("abmof.col_sad").action_w - base.at("abmof.col_sad").action_w,
              d_sads * (e_dsp + e_lut) * 1e-12 * k, 1e-9);
  EXPECT_GT(npc5.at("abmof").idle_w, base.at("abmof").idle_w);  // more DSPs and lanes clocked
  // A larger sensor: scale 0 words span 128 primitives instead of 64, so
  // every scale-0 BRAM access costs twice as much.
  c = {};
  c.memory.sensor_width = 640;
  c.memory.sensor_height = 480;
  const auto vga = power_of(operating_activity(c, op), c);
  EXPECT_GT(vga.at("abmof.rw_slices").action_w, 1.8 * base.at("abmof.rw_slices").action_w);
  EXPECT_GT(vga.at("abmof").idle_w, base.at("abmof").idle_w);
  // Fewer scales: less of everything in ABMOF.
  c = {};
  c.memory.scales = 2;
  const auto two = power_of(operating_activity(c, op), c);
  EXPECT_LT(two.at("abmof").dynamic_w(), base.at("abmof").dynamic_w());
  // The 28 nm what-if: more than 10x lower EDFLOW power (§6.6).
  const auto asic = load_profile(profile_path("asic-28nm"));
  const auto a = estimate_power(asic, estimate_resources({}, asic.calibration),
                                operating_activity({}, op), 100.0);
  EXPECT_LT(a.edflow_dynamic_w * 10, base.edflow_dynamic_w);
}

// The declarations the platform's blocks make where they are built
// (models/pe, platforms/davis346zynq), here under paths of another
// hierarchy: the power follows the declaration, not the instance name.
static PowerDeclarations moved_blocks() {
  using edflow::sim::fifo_power;
  return {{"top.x.slices_a", {"abmof.rw_slices", 0, {{"words_read", "bram18k_read", "abmof_slice"},
                                                     {"words_cleared", "bram18k_clear", "abmof_slice"}}, ""}},
          {"top.x.slices_b", {"abmof.rw_slices", 2, {{"words_read", "bram18k_read", "abmof_slice"}}, ""}},
          {"top.x.sads", {"abmof.col_sad", 1, {{"sad_ops_computed", "sad_dsp", ""}}, ""}},
          {"top.y.corner_ram", {"sfast.rw_sae", -1, {{"ring_pixels_read", "bram18k_read", "sfast_slice"},
                                                    {"words_written", "bram18k_read", "sfast_slice"},
                                                    {"words_written", "bram18k_write", "sfast_slice"}}, ""}},
          {"top.x.q", fifo_power("abmof.streams")},
          {"top.link", {"usb", -1, {{"bytes", "usb_byte", ""}, {"packets", "usb_packet", ""}}, ""}},
          {"top.front.q", fifo_power("aer")},
          {"top.into_ip", fifo_power("aer")},
          {"top.front.sm", {"aer", -1, {{"row_words", "aer_handshake", ""}, {"col_words", "aer_handshake", ""}}, ""}},
          {"top.eye", {"aer", -1, {{"items_in", "events_in", ""}}, ""}},
          {"top.pc", edflow::sim::unpriced_power("off chip")}};
}

TEST(Estimator, ReadsTheStatsSectionByTheDeclarations) {
  nlohmann::json stats = {
      {"top.x.slices_a", {{"words_read", {{"value", 10}}}, {"words_cleared", {{"value", 2}}}}},
      {"top.x.slices_b", {{"words_read", {{"value", 10}}}}},
      {"top.x.sads", {{"sad_ops_computed", {{"value", 1000}}}, {"sad_ops", {{"value", 900}}}}},
      {"top.y.corner_ram", {{"ring_pixels_read", {{"value", 14}}}, {"words_written", {{"value", 1}}}}},
      {"top.x.q", {{"pushes", {{"value", 31}}}, {"pops", {{"value", 31}}}}},
      {"top.link", {{"bytes", {{"value", 4096}}}, {"packets", {{"value", 4}}}}},
      {"top.front.q", {{"pushes", {{"value", 5}}}, {"pops", {{"value", 5}}}}},
      {"top.into_ip", {{"pushes", {{"value", 7}}}, {"pops", {{"value", 7}}}}},
      {"top.front.sm", {{"row_words", {{"value", 3}}}, {"col_words", {{"value", 5}}}}},
      {"top.eye", {{"items_in", {{"value", 9}}}}},
      {"top.pc", {{"packets", {{"value", 4}}}}}};
  const auto a = activity_from_stats(stats, moved_blocks(), 1e-3, SliceAccessWidth{});
  EXPECT_EQ(a.count("abmof.rw_slices", Action::BramRead), 10 * 64 + 10 * 8);  // scale 0 and scale 2 words
  EXPECT_EQ(a.count("abmof.rw_slices", Action::BramClear), 2 * 64);
  EXPECT_EQ(a.count("abmof.col_sad", Action::SadDsp), 1000);  // the lanes computed, padding too
  EXPECT_EQ(a.count("sfast.rw_sae", Action::BramRead), 15 * 8);
  EXPECT_EQ(a.count("sfast.rw_sae", Action::BramWrite), 8);
  EXPECT_EQ(a.count("usb", Action::UsbByte), 4096);
  EXPECT_EQ(a.total(Action::UsbPacket), 4);  // the host's packets are not counted twice
  EXPECT_EQ(a.count("aer", Action::FifoPush), 5 + 7);
  EXPECT_EQ(a.count("aer", Action::AerHandshake), 8);
  EXPECT_EQ(a.count("abmof.streams", Action::FifoPop), 31);
  EXPECT_EQ(a.events_in, 9u);
  EXPECT_EQ(a.modules.count("platform"), 0u);  // nothing falls through to a catch-all
}

// A group that counts power actions but declares no power, or declares an
// action the profile lacks, is a model bug named by its group.
TEST(Estimator, AnUndeclaredOrWronglyDeclaredGroupIsNamed) {
  const nlohmann::json stats = {{"top.somewhere.new_fifo", {{"pushes", {{"value", 3}}}, {"pops", {{"value", 3}}}}},
                                {"top.x.sads", {{"sad_ops_computed", {{"value", 1}}}, {"compares", {{"value", 1}}}}}};
  PowerDeclarations d = moved_blocks();
  EXPECT_EQ(unattributed(stats, d),
            (std::vector<std::string>{"top.somewhere.new_fifo (pops)", "top.somewhere.new_fifo (pushes)",
                                      "top.x.sads (compares)"}));
  try {
    activity_from_stats(stats, d, 1e-3, SliceAccessWidth{});
    ADD_FAILURE() << "an undeclared FIFO was priced";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("top.somewhere.new_fifo (pops)"), std::string::npos) << e.what();
  }
  const nlohmann::json one = {{"top.x.sads", {{"sad_ops_computed", {{"value", 1}}}}}};
  d["top.x.sads"].uses[0].action = "sad_fpu";
  try {
    activity_from_stats(one, d, 1e-3, SliceAccessWidth{});
    ADD_FAILURE() << "an unknown action was priced";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("top.x.sads: its power declaration names action 'sad_fpu'"),
              std::string::npos) << e.what();
  }
}

TEST(Estimator, TimeSeriesUsesWindowDeltas) {
  PowerTimeSeries ts(fpga(), estimate_resources({}, fpga().calibration), 100.0);
  auto op = busy_point();
  op.seconds = 0.001;
  const auto w1 = operating_activity({}, op);
  Activity cum = w1;
  ts.add_snapshot(cum);  // busy first millisecond
  Activity quiet_ms = operating_activity({}, quiet_point());
  quiet_ms.seconds = 0.001;
  cum.seconds += 0.001;  // a quiet second millisecond: counts do not grow
  ts.add_snapshot(cum);
  ASSERT_EQ(ts.windows().size(), 2u);
  EXPECT_NEAR(ts.windows()[0].total_dynamic_w, thesis::kTotalDynamicW, 0.01);
  EXPECT_NEAR(ts.windows()[1].total_dynamic_w, thesis::kTotalDynamicW - thesis::kActivitySwingW, 0.01);
  const auto csv = ts.csv();
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_NE(csv.find("0.001,0.002,"), std::string::npos) << csv;
}

TEST(ReportSection, UsesTheRunConfigurationAndStats) {
  const nlohmann::json stats = {
      {"top.eye", {{"items_in", {{"value", 1000}}}}},
      {"top.x.slices_a", {{"words_read", {{"value", 1000}}}}}};
  const nlohmann::json config = {{"match.npc", {{"value", {2, 1, 1}}}},
                                 {"abmof.sensor_width", {{"value", 640}}},
                                 {"abmof.sensor_height", {{"value", 480}}},
                                 {"clock_mhz", {{"value", 100.0}}}};
  const auto s = power_section(stats, moved_blocks(), 1e-3, config);
  EXPECT_EQ(s["resources"]["abmof"]["dsp"].get<int>(), 2 * 7 * 25 + 7 * 13 + 7 * 7 + 4);
  EXPECT_EQ(s["resources"]["abmof"]["bram18k"].get<int>(), 4 * (128 + 32 + 8));
  // 1000 scale-0 words of 128 primitives each at 12 pJ x activity factor, in 1 ms.
  const double expect = 1000 * 128 * 12e-12 * fpga().calibration.activity / 1e-3;
  EXPECT_NEAR(s["power"]["modules"]["abmof.rw_slices"]["activity_w"].get<double>(), expect, 1e-12);
  EXPECT_GT(s["power"]["energy_per_event_nj"].get<double>(), 0);
  EXPECT_NE(power_summary(s).find("abmof.rw_slices"), std::string::npos);
  // The reorder stage's LUT/FF have no public figure: the section says so
  // (EFAST, not built here, is left to `resources`).
  ASSERT_EQ(s["resources_unmodelled"].size(), 1u);
  EXPECT_EQ(s["resources_unmodelled"][0]["part"], "abmof.reorder_stream");
  EXPECT_NE(s["resources_unmodelled"][0]["note"].get<std::string>().find("Table 6.5"), std::string::npos);
}

TEST(ReferenceTimeline, WindowsSumToTheWholeRun) {
  ReferenceTimeline tl({}, fpga(), 1000, 100.0);
  edflow::ref::EdflowReference whole_ref;
  const edflow::memory::MultiscaleSliceMemory mem;
  ReferenceActivity whole(mem);
  for (int i = 0; i < 20000; ++i) {
    const edflow::Event e{i / 2, static_cast<uint16_t>(60 + (i / 100) % 200),
                          static_cast<uint16_t>(60 + (i * 7) % 120), 1};
    tl.feed(e);
    whole.add(whole_ref.process(e));
  }
  tl.finish();
  const auto& w = tl.series().windows();
  ASSERT_EQ(w.size(), 10u);  // 10 ms of events in 1 ms windows
  double energy = 0;
  for (auto& x : w) energy += x.activity_w * x.seconds;
  const auto all = power_of(whole.activity(0.010));
  EXPECT_NEAR(energy, all.activity_w * 0.010, 1e-9 * energy);
}

// A timed run's bucketed counters, priced window by window: each window has
// the actions of its own time, an action at the run's very end falls in the
// last window, and a run that was not bucketed or overflowed is refused.
TEST(Estimator, TimedRunWindowsHoldTheirOwnActions) {
  edflow::sim::WindowedStats w;
  w.length = 1'000'000'000;  // 1 ms
  w.max_windows = 100;
  const auto d = moved_blocks();
  w.groups = {{"top.x.slices_a", {{"words_read", {{0, 10}, {2, 5}, {3, 1}}}}, d.at("top.x.slices_a")},
              {"top.front.q", {{"pushes", {{1, 4}}}, {"pops", {{1, 3}, {2, 1}}}}, d.at("top.front.q")},
              {"top.eye", {{"items_in", {{0, 2}, {1, 2}}}}, d.at("top.eye")}};
  const auto series = run_power_timeline(w, 3e-3, nlohmann::json::object(), "xc7z100-1");
  ASSERT_EQ(series.windows().size(), 3u);
  EXPECT_DOUBLE_EQ(series.starts()[2], 2e-3);
  const auto bram = [&](size_t k) {
    return series.windows()[k].at("abmof.rw_slices").per_action_w[static_cast<size_t>(Action::BramRead)];
  };
  EXPECT_GT(bram(0), 0);
  EXPECT_EQ(bram(1), 0);
  EXPECT_NEAR(bram(2), bram(0) * 6 / 10, 1e-12);  // window 2 and the action at 3 ms
  EXPECT_EQ(series.windows()[0].at("aer").action_w, 0);
  EXPECT_GT(series.windows()[1].at("aer").per_action_w[static_cast<size_t>(Action::FifoPush)], 0);
  EXPECT_EQ(series.windows()[0].events_in, 2u);
  EXPECT_EQ(series.windows()[1].events_in, 2u);
  EXPECT_EQ(series.windows()[2].events_in, 0u);
  // Constant parts are the same in every window.
  EXPECT_EQ(series.windows()[0].idle_w, series.windows()[2].idle_w);

  w.overflow = true;
  try {
    run_power_timeline(w, 3e-3, nlohmann::json::object(), "xc7z100-1");
    ADD_FAILURE() << "an overflowed run was priced";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("longer --power-window-us"), std::string::npos) << e.what();
  }
  w.overflow = false;
  EXPECT_THROW(run_power_timeline(w, 0.2, nlohmann::json::object(), "xc7z100-1"),
               std::invalid_argument);  // 200 windows of 1 ms: more than the 100 kept
  w.length = 0;
  EXPECT_THROW(run_power_timeline(w, 3e-3, nlohmann::json::object(), "xc7z100-1"),
               std::invalid_argument);
}
