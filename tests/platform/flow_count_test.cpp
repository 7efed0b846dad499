// The flow-vector count a run reports (the density check's valid_vectors,
// which the sweep table, power's energy per vector and the summary show)
// is the number of per-event rows with a valid vector: a corner whose
// event also rotates the slices gets the rotation word (0x7FE), not its
// vector, and is not counted. On every shared recording and the golden
// synthetic stream.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "tests/support/run_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kShared = EDFLOW_SHARED_DIR;

std::vector<fs::path> inputs() {
  std::vector<fs::path> in;
  for (auto& e : fs::directory_iterator(kShared / "data"))
    if (e.path().extension() == ".aedat4") in.push_back(e.path());
  std::sort(in.begin(), in.end());
  in.push_back(kShared / "golden" / "synthetic_square.events.csv.gz");
  return in;
}

// Rows with valid = 1 (column 5 of i,sfast_corner,abmof_word,rotation,valid,ofx,ofy).
uint64_t valid_rows(const fs::path& rows) {
  std::ifstream f(rows);
  std::string line;
  std::getline(f, line);  // header
  uint64_t n = 0;
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (int c = 0; c < 5 && std::getline(ss, cell, ','); ++c) {
    }
    n += cell == "1";
  }
  return n;
}

}  // namespace

TEST(FlowCount, ReportedVectorsAreTheRowsValidVectors) {
  const auto all = inputs();
  ASSERT_GE(all.size(), 3u) << "expected the shared recordings in " << kShared / "data";
  for (const auto& in : all) {
    const std::string rows =
        fs::temp_directory_path() / ("edflow_flow_count_" + std::to_string(::getpid()) + ".rows.csv");
    const json r = edflow::test::run_edflow("--input " + in.string() + " --rows " + rows);
    ASSERT_FALSE(r.is_discarded()) << in << ": no report";
    const uint64_t reported =
        r["stats"]["top.edflow.abmof.density_check_and_feedback"]["valid_vectors"]["value"].get<uint64_t>();
    const uint64_t rotations =
        r["stats"]["top.edflow.abmof.density_check_and_feedback"]["rotation_words"]["value"].get<uint64_t>();
    EXPECT_GT(rotations, 0u) << in;  // the case in question occurs only with rotations
    EXPECT_EQ(reported, valid_rows(rows)) << in;
    fs::remove(rows);
  }
}
