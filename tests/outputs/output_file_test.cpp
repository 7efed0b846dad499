// OutputFile and PathCheck alone: a file appears whole or not at all, every
// write error is seen, and an output that is an input or another output is
// refused however it is named.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/output_file.h"
#include "common/output_guard.h"

namespace fs = std::filesystem;
using edflow::output::OutputError;
using edflow::output::OutputFile;
using edflow::output::PathCheck;

namespace {

struct Dir {
  fs::path path = fs::temp_directory_path() / ("edflow_out_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Dir() { fs::create_directories(path); }
  ~Dir() { fs::remove_all(path); }
  std::string file(const std::string& n) const { return (path / n).string(); }
  size_t entries() const { return static_cast<size_t>(std::distance(fs::directory_iterator(path), {})); }
};

std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void put(const std::string& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string refusal(const PathCheck& c) {
  try {
    c.check();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(OutputFile, AppearsOnlyAtCommitAndReplacesThePreviousWhole) {
  Dir d;
  const std::string p = d.file("rows.csv");
  put(p, "previous\n");
  {
    OutputFile f(p);
    f.write("new ");
    f.ostream() << "text\n";
    EXPECT_TRUE(slurp(p) == "previous\n") << "the old file stays until commit";
    f.commit();
  }
  EXPECT_TRUE(slurp(p) == "new text\n");
  EXPECT_EQ(d.entries(), 1u) << "no temporary left";
}

TEST(OutputFile, WithoutCommitLeavesNothingAndThePreviousFileIntact) {
  Dir d;
  const std::string p = d.file("report.json");
  put(p, "previous\n");
  {
    OutputFile f(p);
    f.write(std::string(100000, 'x'));
  }
  EXPECT_TRUE(slurp(p) == "previous\n");
  EXPECT_EQ(d.entries(), 1u);
  { OutputFile f(d.file("new.json")); }
  EXPECT_FALSE(fs::exists(d.file("new.json")));
}

TEST(OutputFile, ThroughASymlinkReplacesTheTargetAndKeepsTheLink) {
  Dir d;
  put(d.file("real.csv"), "old");
  fs::create_symlink(d.file("real.csv"), d.file("link.csv"));
  edflow::output::write_file(d.file("link.csv"), "new");
  EXPECT_TRUE(fs::is_symlink(d.file("link.csv")));
  EXPECT_TRUE(slurp(d.file("real.csv")) == "new");
}

TEST(OutputFile, DevFullFailsNamingThePath) {
  try {
    edflow::output::write_file("/dev/full", "some text\n");
    FAIL() << "/dev/full accepted a write";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(edflow::output::write_file("/dev/null", "discarded"));
}

TEST(OutputFile, FullDiskLeavesNoFile) {
  // A file size limit stands in for a full disk: with SIGXFSZ ignored the
  // write fails with EFBIG, as on ENOSPC.
  Dir d;
  const std::string p = d.file("big.csv");
  put(p, "previous\n");
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{64 * 1024, 64 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    try {
      OutputFile f(p);
      for (int i = 0; i < 1000; ++i) f.write(std::string(1000, 'y') + "\n");
      f.commit();
      ::_exit(0);
    } catch (const OutputError& e) {
      ::_exit(std::string(e.what()).find(p) != std::string::npos ? 3 : 4);
    }
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << "the error names the file";
  EXPECT_TRUE(slurp(p) == "previous\n");
  EXPECT_EQ(d.entries(), 1u) << "the temporary is removed";
}

TEST(OutputFile, UnwritablePlacesAreErrorsAtOpen) {
  Dir d;
  EXPECT_THROW(OutputFile(d.file("no/such/folder/x.json")), OutputError);
  EXPECT_THROW(OutputFile(d.path.string()), OutputError);
  put(d.file("plain"), "");
  EXPECT_THROW(OutputFile(d.file("plain/x.json")), OutputError);
}

TEST(PathCheck, AnOutputThatIsAnInputIsRefusedByEveryName) {
  Dir d;
  put(d.file("rec.aedat4"), "bytes");
  fs::create_symlink(d.file("rec.aedat4"), d.file("sym.aedat4"));
  fs::create_hard_link(d.file("rec.aedat4"), d.file("hard.aedat4"));
  for (const std::string& out : {d.file("rec.aedat4"), d.file("sym.aedat4"), d.file("hard.aedat4"),
                                (d.path / "." / "rec.aedat4").string()}) {
    const std::string why = refusal(PathCheck().input(d.file("rec.aedat4"), "--input").output(out, "--report"));
    EXPECT_NE(why.find("same file as the input --input"), std::string::npos) << out << ": " << why;
  }
  EXPECT_TRUE(slurp(d.file("rec.aedat4")) == "bytes");
}

TEST(PathCheck, TwoOutputsOnOneFileAreRefusedEvenBeforeTheyExist) {
  Dir d;
  const std::string why = refusal(PathCheck().output(d.file("f"), "--report").output(d.file("./f"), "--rows"));
  EXPECT_NE(why.find("--rows"), std::string::npos) << why;
  EXPECT_NE(why.find("same file as --report"), std::string::npos) << why;
  EXPECT_EQ(refusal(PathCheck().output(d.file("a"), "--report").output(d.file("b"), "--rows")), "accepted");
  EXPECT_EQ(refusal(PathCheck().output("/dev/null", "--report").output("/dev/null", "--rows")), "accepted");
}

TEST(PathCheck, MissingFolderAndFolderInputAreNamed) {
  Dir d;
  const std::string why = refusal(PathCheck().output(d.file("nope/r.json"), "--report"));
  EXPECT_NE(why.find("--report"), std::string::npos) << why;
  EXPECT_NE(why.find("does not exist"), std::string::npos) << why;
  const std::string dir = refusal(PathCheck().input(d.path.string(), "--config"));
  EXPECT_NE(dir.find("--config " + d.path.string() + ": is a folder"), std::string::npos) << dir;
}
