// The real program under a real X server (xvfb-run): each panel's --screenshot, in English and in
// German, is written, is a picture of the window and not a blank, and differs from panel to panel.
// Skipped, saying so, where xvfb-run is not installed (scripts/setup.sh installs it).
#include <cstdlib>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/support/test_paths.h"
#include "tests/widgets/widgets_test_support.h"

namespace sv::test {
namespace {

bool HaveXvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// Runs the GUI on the small recording and returns its exit code.
int Screenshot(const std::string& args, const std::filesystem::path& png) {
  const std::string cmd = "xvfb-run -a -s '-screen 0 1600x1000x24' " + std::string(SV_GUI_PATH) + " '" + SmallRecording().string() +
                          "' " + args + " --screenshot '" + png.string() + "' >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Share of pixels that differ from the most common grey: a blank or one-colour window has none.
double Busy(const cv::Mat& image) {
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  cv::Mat hist;
  const int bins[] = {256};
  const float range[] = {0, 256};
  const float* ranges[] = {range};
  const int channels[] = {0};
  cv::calcHist(&grey, 1, channels, cv::Mat(), hist, 1, bins, ranges);
  double top = 0;
  cv::minMaxLoc(hist, nullptr, &top);
  return 1.0 - top / static_cast<double>(grey.total());
}

TEST(GuiScreenshotTest, EveryPanelInEnglishAndGermanIsAPictureOfTheWindow) {
  if (!HaveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb); skipping";
  ScratchDir dir;
  std::vector<cv::Mat> shots;
  for (const std::string panel : {"pipeline", "colours", "parameters", "kinematics"}) {
    for (const std::string lang : {"en", "de"}) {
      const auto png = dir / (panel + "_" + lang + ".png");
      ASSERT_EQ(Screenshot("--panel " + panel + " --lang " + lang, png), 0) << panel << " " << lang;
      const cv::Mat image = cv::imread(png.string());
      ASSERT_FALSE(image.empty()) << png;
      EXPECT_GE(image.cols, 800);
      EXPECT_GE(image.rows, 600);
      EXPECT_GT(Busy(image), 0.3) << png << " looks blank";
      shots.push_back(image);
    }
  }
  // Different panels show different things; the two languages differ in their words.
  auto differs = [](const cv::Mat& a, const cv::Mat& b) {
    if (a.size() != b.size()) return true;
    cv::Mat d;
    cv::absdiff(a, b, d);
    return cv::countNonZero(d.reshape(1)) > 1000;
  };
  EXPECT_TRUE(differs(shots[0], shots[2]));
  EXPECT_TRUE(differs(shots[2], shots[4]));
  EXPECT_TRUE(differs(shots[0], shots[1]));
}

TEST(GuiScreenshotTest, BadArgumentsExitWithTwo) {
  if (!HaveXvfb()) GTEST_SKIP() << "xvfb-run is not installed; skipping";
  ScratchDir dir;
  EXPECT_EQ(Screenshot("--panel nosuch", dir / "x.png"), 2);
  EXPECT_EQ(Screenshot("--lang fr", dir / "x.png"), 2);
  test::WriteText(dir / "bad.yaml", "%YAML:1.0\n---\nnot_a_key: 1\n");
  EXPECT_EQ(Screenshot("--config '" + (dir / "bad.yaml").string() + "'", dir / "x.png"), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

}  // namespace
}  // namespace sv::test
