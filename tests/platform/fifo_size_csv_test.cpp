// fifo-size's CSV (apps/fifo_size_table.cpp): every field a CSV reader can
// split back, whatever text the JSON holds (a saving the resource model
// could not price is the model's message, which may hold commas).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/fifo_size_table.h"

namespace {

using nlohmann::json;

// RFC 4180 fields of one line.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

TEST(FifoSizeCsv, ARejectionMessageWithCommasStaysOneField) {
  const std::string why = "the resource model rejects it: depth 0, below 1 (range 1..65536)";
  json f = {{"name", "edflow.fifo.abmof_event"}, {"as_built", 30}, {"advised", 1}, {"joint", 1},
            {"max_occupancy_as_built", 10.0}, {"bram18k_saved", why}, {"lut_saved", why},
            {"ff_saved", why}, {"usb_fifo", {{"bram18k_saved", 0}, {"lut_saved", 0.0}, {"ff_saved", 0.0}}},
            {"limit_below_advised", "say \"range minimum\""}};
  const json r = {{"fifos", json::array({f})}};
  std::istringstream csv(edflow::app::csv_of(r));
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  const auto h = fields(header), v = fields(row);
  ASSERT_EQ(v.size(), h.size()) << row;
  EXPECT_EQ(v[5], why);
  EXPECT_EQ(v[6], why);
  EXPECT_EQ(v[8], "0");
  EXPECT_EQ(v.back(), "say \"range minimum\"");
}

}  // namespace
