// The HTML page of a run (tools/plot_run.py --html, issue 20) in a real
// headless browser, Debian's chromium (setup.sh installs it; its absence is
// a failure, not a skip): the page loads from its one file, every plot it
// embeds decodes (the page's own count after the load event, read from the
// DOM chromium dumps), its tables are there, and a screenshot of it is a
// picture with the plots' colours in it.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/pictures/picture_tool.h"

using namespace edflow::test;

namespace {

const std::string kPlot = std::string(EDFLOW_SOURCE_DIR) + "/tools/plot_run.py";

std::string chromium(const TempDir& dir, const std::string& args) {
  return "chromium --headless --no-sandbox --disable-gpu --user-data-dir=" + (dir / "profile") + " " + args;
}

TEST(HtmlPage, LoadsInChromiumWithEveryImageDecoded) {
  ASSERT_EQ(std::system("command -v chromium > /dev/null"), 0)
      << "chromium not found: setup.sh installs Debian's chromium for this test";
  TempDir dir("html");
  ASSERT_EQ(run_command(kTool + " run --quiet --input " + kSample + " --series " + (dir / "s.csv") +
                            " --series-window-us 10000 --power --vcd " + (dir / "k.vcd") +
                            " --vcd-signals '*threshold.value' --vcd-signals '*delta_ts.value' --report " +
                            (dir / "r.json"), dir), 0);
  std::string err;
  ASSERT_EQ(run_command(kPlot + " --report " + (dir / "r.json") + " --series " + (dir / "s.csv") + " --vcd " +
                            (dir / "k.vcd") + " --html " + (dir / "page"), dir, &err), 0) << err;
  const std::string page = "file://" + (dir / "page/index.html");
  ASSERT_EQ(std::system((chromium(dir, "--dump-dom " + page) + " > " + (dir / "dom.html") + " 2> /dev/null").c_str()),
            0);
  const std::string dom = text_of(dir / "dom.html");
  // Six plots: FIFO occupancy, service II, latency CDF, k and slice duration, power over time and per module.
  EXPECT_NE(dom.find("images: 6 of 6 decoded"), std::string::npos) << dom.substr(dom.size() > 600 ? dom.size() - 600 : 0);
  for (const char* heading : {"Processing elements", "FIFOs", "Power over time", "Power per module", "Findings"})
    EXPECT_NE(dom.find(heading), std::string::npos) << heading;
  EXPECT_NE(dom.find("abmof.s1.reorder_stream"), std::string::npos);
  ASSERT_EQ(run_command(chromium(dir, "--screenshot=" + (dir / "shot.png") + " --window-size=1280,1600 " + page), dir), 0);
  const cv::Mat shot = cv::imread(dir / "shot.png");
  ASSERT_EQ(shot.cols, 1280);
  ASSERT_EQ(shot.rows, 1600);
  // The plots' colours: the page's own style is black, white and grey only.
  size_t coloured = 0;
  for (int y = 0; y < shot.rows; ++y)
    for (int x = 0; x < shot.cols; ++x) {
      const cv::Vec3b p = shot.at<cv::Vec3b>(y, x);
      coloured += std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 80;
    }
  EXPECT_GT(coloured, 2000u);
}

}  // namespace
