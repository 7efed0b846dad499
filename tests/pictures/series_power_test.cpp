// Power per --series window (issue 20, thesis Fig. 6.20 over time): with
// --power the series CSV and the report's power section carry each window's
// power, priced from the window's own actions; the other series rows and
// the --power-timeline file stay as they were; a series window is the
// time-weighted mean of the timeline windows it is made of, and the windows'
// energies add up to the whole run's. The fitted calibration factors are
// named in the report.
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/pictures/picture_tool.h"

using namespace edflow::test;
using nlohmann::json;

namespace {

// (t_start_us, block, series) -> value of a --series CSV's rows of `block_prefix`.
std::map<std::tuple<double, std::string, std::string>, double> rows_of(const std::string& csv, const std::string& prefix,
                                                                      std::string* others = nullptr) {
  std::map<std::tuple<double, std::string, std::string>, double> out;
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string c[5];
    for (auto& cell : c) std::getline(ss, cell, ',');
    if (c[2].rfind(prefix, 0) == 0) out[{std::stod(c[0]), c[2], c[3]}] = std::stod(c[4]);
    else if (others) *others += line + "\n";
  }
  return out;
}

TEST(SeriesPower, PerSeriesWindowFromItsOwnActions) {
  TempDir dir("series_power");
  const std::string run = kTool + " run --quiet --input " + kSample + " --series-window-us 20000 ";
  ASSERT_EQ(run_command(run + "--series " + (dir / "plain.csv"), dir), 0);
  ASSERT_EQ(run_command(kTool + " run --quiet --input " + kSample + " --power-timeline " + (dir / "alone.csv") +
                            " --power-window-us 10000", dir), 0);
  ASSERT_EQ(run_command(run + "--series " + (dir / "s.csv") + " --power --power-timeline " + (dir / "p.csv") +
                            " --power-window-us 10000 --report " + (dir / "r.json"), dir), 0);
  std::string others;
  const auto power = rows_of(text_of(dir / "s.csv"), "power", &others);
  EXPECT_EQ("t_start_us,t_end_us,block,series,value\n" + others, text_of(dir / "plain.csv"));
  EXPECT_EQ(text_of(dir / "p.csv"), text_of(dir / "alone.csv"));
  // Series window [20 k, 20 (k+1)) ms = timeline windows 2k and 2k+1 (10 ms each).
  std::stringstream tl(text_of(dir / "p.csv"));
  std::string line;
  std::getline(tl, line);
  std::vector<std::pair<double, double>> activity;  // (seconds, W) per timeline window
  while (std::getline(tl, line)) {
    std::stringstream ss(line);
    std::string c[7];
    for (auto& cell : c) std::getline(ss, cell, ',');
    activity.emplace_back(std::stod(c[1]) - std::stod(c[0]), std::stod(c[6]));
  }
  const json r = json::parse(text_of(dir / "r.json"));
  const json& s = r["power"]["series"];
  ASSERT_EQ(s["windows"].get<size_t>(), (activity.size() + 1) / 2);
  double energy = 0, seconds = 0;
  for (size_t k = 0; k < s["windows"].get<size_t>(); ++k) {
    double e = 0, t = 0;
    for (size_t i = 2 * k; i < std::min(2 * k + 2, activity.size()); ++i)
      e += activity[i].first * activity[i].second, t += activity[i].first;
    EXPECT_NEAR(s["activity_w"][k].get<double>(), e / t, 1e-8 * e / t) << "window " << k;  // the CSV: 9 digits
    EXPECT_NEAR(power.at({20000.0 * k, "power", "activity_w"}), e / t, 1e-8 * e / t) << "window " << k;
    EXPECT_GT(power.at({20000.0 * k, "power.abmof.rw_slices", "activity_w"}), 0);
    energy += s["total_dynamic_w"][k].get<double>() * t, seconds += t;
  }
  const json& whole = r["power"]["power"];
  EXPECT_NEAR(energy, whole["total_dynamic_w"].get<double>() * whole["seconds"].get<double>(), 1e-9 * energy);
  EXPECT_NEAR(seconds, whole["seconds"].get<double>(), 1e-12);
  EXPECT_EQ(s["fitted_calibration"]["activity"], r["power"]["profile"]["calibration"]["activity"]);
}

}  // namespace

// The series CSV's times are exact: a window end of 1234567 us is written
// so, not rounded to six significant digits (1.23457e+06).
TEST(SeriesCsv, WindowTimesAreExact) {
  TempDir dir("series_exact");
  ASSERT_EQ(run_command(kTool + " run --quiet --input " + kSample + " --series-window-us 1234567 --series " +
                            (dir / "s.csv"), dir), 0);
  const std::string csv = text_of(dir / "s.csv");
  EXPECT_NE(csv.find("\n0,1234567,"), std::string::npos) << csv.substr(0, 300);
  EXPECT_EQ(csv.find("e+"), std::string::npos) << csv.substr(0, 300);
}
