// Sweep files: a killed sweep resumes with only the remaining runs, a repeated
// one reuses everything, and the CSV equals that of an uninterrupted sweep.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <sstream>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/run_tool.h"
#include "tests/support/spawn_tool.h"

namespace fs = std::filesystem;

namespace {

const std::string kShared = EDFLOW_SHARED_DIR;

using edflow::test::run_tool;
using Out = edflow::test::ToolOutput;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

size_t results_in(const fs::path& dir) {
  size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    n += e.path().extension() == ".json" && e.path().filename().string()[0] != '.';
  return n;
}

struct Folder {
  fs::path dir = fs::temp_directory_path() / ("edflow_sweep_resume_" + std::to_string(::getpid()));
  Folder() { fs::create_directories(dir); }
  ~Folder() { fs::remove_all(dir); }
  // 8 runs of the sample recording: 2 NPC x 4 ABMOF input FIFO depths.
  fs::path sweep(const std::string& name, const std::string& second_objective = "output.corners") const {
    const fs::path p = dir / (name + ".toml");
    std::ofstream(p) << "[sweep]\nresults = \"" << name << ".results\"\n"
                     << "[input]\nrecording = \"data/davis346-sample.aedat4\"\n"
                     << "[[axis]]\nname = \"match.npc[0]\"\nvalues = [3, 2]\n"
                     << "[[axis]]\nname = \"edflow.fifo.abmof_input\"\nstart = 20\nstop = 50\nstep = 10\n"
                     << "[pareto]\n\"latency.p99_us\" = \"min\"\n\"" << second_objective << "\" = \"max\"\n";
    return p;
  }
};

}  // namespace

TEST(SweepResume, AKilledSweepRunsOnlyWhatIsLeftAndGivesTheSameCsv) {
  Folder f;
  const fs::path whole = f.sweep("whole"), killed = f.sweep("killed");
  // Pareto over a parameter is no figure: found after the first run, naming the closest figures.
  Out o = run_tool("sweep -q " + f.sweep("typo", "match.npc[0]").string() + " --shared-dir " + kShared);
  ASSERT_NE(o.code, 0);
  EXPECT_NE(o.text.find("no figure 'match.npc[0]'"), std::string::npos) << o.text;
  EXPECT_EQ(results_in(f.dir / "typo.results"), 1u);
  o = run_tool("sweep -q -j 1 " + whole.string() + " --shared-dir " + kShared);
  ASSERT_EQ(o.code, 0) << o.text;
  EXPECT_NE(o.text.find("ran 8, reused 0"), std::string::npos) << o.text;

  const fs::path res = f.dir / "killed.results";
  edflow::test::SpawnOptions kill_at_3;
  kill_at_3.limit_s = 60;
  kill_at_3.send_signal = SIGKILL;
  kill_at_3.signal_when = [&] { return results_in(res) >= 3; };
  kill_at_3.quiet = true;
  edflow::test::spawn_edflow({"sweep", "-j", "1", killed.string(), "--shared-dir", kShared}, kill_at_3);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // the orphaned run in flight ends
  const size_t done = results_in(res);
  ASSERT_GE(done, 3u);
  ASSERT_LT(done, 8u) << "the sweep finished before it was killed";

  o = run_tool("sweep -j 1 " + killed.string() + " --shared-dir " + kShared);
  ASSERT_EQ(o.code, 0) << o.text;
  EXPECT_NE(o.text.find("ran " + std::to_string(8 - done) + ", reused " + std::to_string(done)), std::string::npos)
      << o.text;
  EXPECT_EQ(slurp(res / "sweep.csv"), slurp(f.dir / "whole.results" / "sweep.csv"));
  EXPECT_NE(slurp(res / "sweep.csv").find(",pareto\n"), std::string::npos);

  o = run_tool("sweep -q " + killed.string() + " --shared-dir " + kShared);  // all done: nothing runs
  EXPECT_NE(o.text.find("ran 0, reused 8"), std::string::npos) << o.text;
  o = run_tool("sweep collect " + killed.string() + " --shared-dir " + kShared + " --csv " +
               (f.dir / "c.csv").string());
  ASSERT_EQ(o.code, 0) << o.text;
  EXPECT_EQ(slurp(f.dir / "c.csv"), slurp(res / "sweep.csv"));
}

TEST(SweepFile, MistakesNameFileAndLine) {
  Folder f;
  const fs::path p = f.dir / "bad.toml";
  std::ofstream(p) << "[sweep]\n[input]\nrecording = \"data/davis346-sample.aedat4\"\n[[axis]]\nname = \"match.npc[0]\"\nvalue = [1]\n";
  Out o = run_tool("sweep " + p.string() + " --shared-dir " + kShared);
  EXPECT_NE(o.code, 0);
  EXPECT_NE(o.text.find(p.string() + ":6: unknown key 'value' in [[axis]]"), std::string::npos) << o.text;
  std::ofstream(p) << "[input]\nrecording = \"data/davis346-sample.aedat4\"\n[[axis]]\nname = \"match.npc_fin\"\nvalues = [1]\n";
  o = run_tool("sweep " + p.string() + " --shared-dir " + kShared);
  EXPECT_NE(o.text.find(":3: no parameter 'match.npc_fin'"), std::string::npos) << o.text;
}

TEST(Scenario, FailedExpectationsAreNamedWithTheirValues) {
  Folder f;
  const fs::path p = f.dir / "s.toml";
  std::ofstream(p) << "[input]\nrecording = \"data/davis346-sample.aedat4\"\n[ci]\nto_us = 100000\n"
                   << "[expect]\n\"drops.total\" = { eq = 0 }\n\"run.events_in\" = { ge = 5000 }\n"
                   << "\"output.corners\" = { approx = 100, tolerance = 5 }\n";
  Out o = run_tool("scenario run " + p.string() + " --shared-dir " + kShared);
  EXPECT_EQ(o.code, 1) << o.text;
  EXPECT_NE(o.text.find(":7: run.events_in = 3938, expected ge 5000"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find(":8: output.corners = 340, expected approx 100 +- 5"), std::string::npos) << o.text;
  EXPECT_EQ(o.text.find("drops.total ="), std::string::npos) << o.text;  // that one holds
  o = run_tool("scenario run --full " + p.string() + " --shared-dir " + kShared);  // the whole sample
  EXPECT_NE(o.text.find("output.corners = 1050"), std::string::npos) << o.text;  // the golden sample's
  EXPECT_EQ(o.text.find("run.events_in ="), std::string::npos) << o.text;  // 6676 >= 5000 holds
  std::ofstream(p) << "[input]\nrecording = \"data/davis346-sample.aedat4\"\n[expect]\n\"fifo.edflow.abmof_inputs.max\" = { le = 3 }\n";
  o = run_tool("scenario run " + p.string() + " --shared-dir " + kShared);
  EXPECT_NE(o.code, 0);
  EXPECT_NE(o.text.find(":4: no figure 'fifo.edflow.abmof_inputs.max'; closest: fifo.edflow.abmof_input.max"),
            std::string::npos) << o.text;
}

TEST(SweepFile, LatinHypercubeSamplesAreSeededAndStratified) {
  Folder f;
  const fs::path p = f.dir / "lhs.toml";
  std::ofstream(p) << "[sweep]\nfigures = [\"drops.total\"]\n[input]\ngenerate = \"random:rate_meps=1,events=500,seed=1\"\n"
                   << "[[axis]]\nname = \"input.time_scale\"\nvalues = [1, 2]\n"
                   << "[sample]\nmethod = \"latin-hypercube\"\ncount = 4\nseed = 3\n"
                   << "[[sample.axis]]\nname = \"edflow.fifo.abmof_input\"\nmin = 10\nmax = 49\ninteger = true\n";
  Out o = run_tool("sweep -q " + p.string());  // a generated stream needs no shared folder
  ASSERT_EQ(o.code, 0) << o.text;
  const std::string csv = slurp(f.dir / "lhs.results" / "sweep.csv");
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "run,key,input.time_scale,edflow.fifo.abmof_input,status,drops.total");
  std::vector<int> quarter_seen(4, 0);
  for (int i = 0; std::getline(in, line); ++i) {  // 2 grid values x 4 samples, the grid slowest
    const auto c1 = line.find(',', line.find(',') + 1), c2 = line.find(',', c1 + 1), c3 = line.find(',', c2 + 1);
    EXPECT_EQ(line.substr(c1 + 1, c2 - c1 - 1), i < 4 ? "1" : "2") << line;
    const int depth = std::stoi(line.substr(c2 + 1, c3 - c2 - 1));
    ASSERT_GE(depth, 10);
    ASSERT_LE(depth, 49);
    if (i < 4) ++quarter_seen[std::min(3, (depth - 10) * 4 / 40)];
  }
  EXPECT_EQ(quarter_seen, std::vector<int>(4, 1)) << csv;  // one sample per stratum
  fs::remove_all(f.dir / "lhs.results");
  EXPECT_EQ(run_tool("sweep -q " + p.string()).code, 0);
  EXPECT_EQ(slurp(f.dir / "lhs.results" / "sweep.csv"), csv);  // the seed fixes the samples
}
