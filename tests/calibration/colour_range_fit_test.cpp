// Colour tuning from samples: robust fits, hue wrap-around, growing and shrinking, and the field
// green suggestion on a rendered frame.
#include "calibration/colour_range_fit.h"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/synth/synth_recording.h"
#include "vision/io/recording.h"
#include "tests/support/test_paths.h"

namespace sv::calibration {
namespace {

using vision::HsvRange;

std::vector<cv::Vec3b> Cloud(int h, int s, int v, int spread, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> d(0, spread);
  std::vector<cv::Vec3b> out;
  for (int i = 0; i < n; ++i) {
    const int hh = ((h + static_cast<int>(std::lround(d(rng)))) % 180 + 180) % 180;
    out.emplace_back(static_cast<uchar>(hh), cv::saturate_cast<uchar>(s + d(rng)), cv::saturate_cast<uchar>(v + d(rng)));
  }
  return out;
}

TEST(ColourRangeFitTest, PercentilesIgnoreAFewOutliers) {
  auto px = Cloud(60, 150, 120, 4, 2000, 1);
  for (int i = 0; i < 5; ++i) px.emplace_back(10, 250, 250);  // a few stray pixels
  const HsvRange r = FitHsvRange(px);
  EXPECT_LE(r.h_min, 60 - 8);
  EXPECT_GE(r.h_max, 60 + 8);
  EXPECT_GT(r.h_min, 40);  // the strays at H 10 did not drag the range
  EXPECT_LT(r.s_max, 200);
  EXPECT_TRUE(r.Contains(cv::Vec3b(60, 150, 120)));
  EXPECT_FALSE(r.Contains(cv::Vec3b(10, 250, 250)));
}

TEST(ColourRangeFitTest, HueWrapsAroundForReds) {
  const auto px = Cloud(178, 200, 200, 3, 1000, 2);  // reds on both sides of 0/180
  const HsvRange r = FitHsvRange(px);
  EXPECT_GT(r.h_min, r.h_max) << r.h_min << ".." << r.h_max;  // wraps
  EXPECT_TRUE(r.Contains(cv::Vec3b(179, 200, 200)));
  EXPECT_TRUE(r.Contains(cv::Vec3b(2, 200, 200)));
  EXPECT_FALSE(r.Contains(cv::Vec3b(90, 200, 200)));
  std::string why;
  EXPECT_TRUE(r.Check(&why)) << why;
}

TEST(ColourRangeFitTest, GrowingTakesInNewPixelsAndNeverShrinks) {
  const HsvRange start{40, 80, 100, 200, 50, 200};
  const auto px = Cloud(85, 90, 210, 2, 300, 3);
  const HsvRange r = GrowToInclude(start, px);
  EXPECT_TRUE(r.Contains(cv::Vec3b(85, 90, 210)));
  EXPECT_LE(r.h_min, start.h_min);
  EXPECT_GE(r.h_max, 85);
  EXPECT_LE(r.s_min, 90);
  EXPECT_EQ(r.s_max, start.s_max);
  EXPECT_GE(r.v_max, 210);
  // Hue grows the short way round: 170 from [5, 20] wraps instead of covering 20..170.
  const HsvRange red = GrowToInclude({5, 20, 100, 255, 100, 255}, Cloud(170, 200, 200, 1, 100, 4));
  EXPECT_GT(red.h_min, red.h_max);
  EXPECT_FALSE(red.Contains(cv::Vec3b(90, 200, 200)));
}

TEST(ColourRangeFitTest, ShrinkingLeavesOutTheNegativesAndKeepsThePositives) {
  const HsvRange start{30, 90, 0, 255, 0, 255};
  const auto grass = Cloud(60, 160, 120, 5, 800, 5);
  const auto line = Cloud(60, 30, 220, 5, 200, 6);  // unsaturated and bright: a painted line
  const HsvRange r = ShrinkToExclude(start, line, grass);
  EXPECT_EQ(std::count_if(line.begin(), line.end(), [&](auto& p) { return r.Contains(p); }), 0);
  EXPECT_GE(std::count_if(grass.begin(), grass.end(), [&](auto& p) { return r.Contains(p); }), 790);
  EXPECT_EQ(r.h_min, start.h_min);  // the hue had nothing to do with it
  EXPECT_EQ(r.h_max, start.h_max);
  // Without positives it still leaves out a marked pixel, with the smallest move.
  const HsvRange one = ShrinkToExclude(start, {cv::Vec3b(88, 100, 100)}, {});
  EXPECT_FALSE(one.Contains(cv::Vec3b(88, 100, 100)));
  EXPECT_EQ(one.h_max, 87);
}

TEST(ColourRangeFitTest, PixelsInDiscAndRectAreClippedToTheImage) {
  cv::Mat hsv(10, 10, CV_8UC3, cv::Scalar(1, 2, 3));
  EXPECT_EQ(PixelsInDisc(hsv, {5, 5}, 0).size(), 1u);
  EXPECT_EQ(PixelsInDisc(hsv, {5, 5}, 1).size(), 5u);
  EXPECT_EQ(PixelsInDisc(hsv, {0, 0}, 1).size(), 3u);
  EXPECT_EQ(PixelsInRect(hsv, {8, 8, 5, 5}).size(), 4u);
  EXPECT_TRUE(PixelsInRect(hsv, {20, 20, 5, 5}).empty());
}

TEST(ColourRangeFitTest, FieldGreenSuggestionFromARenderedFrameCoversTheCarpet) {
  test::ScratchDir dir;
  vision::SynthOptions o;
  o.out = dir / "rec";
  o.frames = 1;
  o.seed = 7;
  o.lightings = {vision::Lighting::kNormal};
  ASSERT_TRUE(vision::WriteSynthRecording(o).ok());
  auto rec = vision::ReadRecording(dir / "rec");
  ASSERT_TRUE(rec.ok());
  const cv::Mat bgr = cv::imread(rec->FramePath(0).string());
  const cv::Mat field = cv::imread((dir / "rec/labels/field/000000.png").string(), cv::IMREAD_GRAYSCALE);
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  const auto s = SuggestFieldGreen(hsv);
  ASSERT_TRUE(s.has_value());
  // Most of the true carpet is in the suggested range, and little of what is not carpet.
  int carpet = 0, carpet_in = 0, other = 0, other_in = 0;
  for (int y = 0; y < hsv.rows; ++y)
    for (int x = 0; x < hsv.cols; ++x) {
      const bool in = s->range.Contains(hsv.at<cv::Vec3b>(y, x));
      if (field.at<uchar>(y, x)) { ++carpet; carpet_in += in; } else { ++other; other_in += in; }
    }
  ASSERT_GT(carpet, 1000);
  EXPECT_GT(static_cast<double>(carpet_in) / carpet, 0.85);
  if (other > 1000) {
    EXPECT_LT(static_cast<double>(other_in) / other, 0.3);
  }
  // A grey frame has no green to suggest.
  EXPECT_FALSE(SuggestFieldGreen(cv::Mat(20, 20, CV_8UC3, cv::Scalar(0, 0, 128))).has_value());
}

}  // namespace
}  // namespace sv::calibration
